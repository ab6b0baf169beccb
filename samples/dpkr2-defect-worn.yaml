# The same defect as samples/dpkr2-defect-new.yaml (16 mm lateral cosine over 12 m, both rails,
# 30 m/s), the leading wheelset (ws1) on worn wheels, the other three on new GOST 10791 wheels:
# the forensic workflow of issue 13, item 5. The worn profile samples/profiles/GOST-10791-worn.csv
# is SYNTHETIC (docs/scripts/build_worn_profile.py: the new profile with its flange 6 mm thinner,
# Sd 27 mm, and a 2 mm hollow tread): it stands in for the profilometer measurement of the
# derailed car's wheels, which an investigation would name here instead.
# Measured 2026-12-17 (railforce 0.7.0: the flange's spin, the wheelset rolling freely),
# maxima over the whole run: directing force (simulated flange force) ws1
# 51.29 kN (73.48 with new wheels), ws2 45.74 (35.62), ws3 73.33, ws4 34.70 kN; raw Y/Q ws1
# 0.509 (0.695), ws2 0.447 (0.360); Y/Q over 2 m (EN 14363) ws1 left 0.322 (0.450), ws2 left
# 0.342 (0.226), governing ws3 left 0.444 against the limit 0.943 (Nadal at the profiles' 60
# deg flank, mu 0.30); verdict SATISFIED.
# The thin flange touches at 14.6 mm instead of 8.2 mm, so the leading wheelset strikes later
# and softer and the trailing wheelset of the bogie takes more of the guidance.
# Run it:   railforce simulate samples/dpkr2-defect-worn.yaml --out out/dpkr2-defect-worn
#           railforce report out/dpkr2-defect-worn --out out/dpkr2-defect-worn.pdf
title: "DPKr-2 on a 16 mm lateral defect at 30 m/s, leading wheelset worn (synthetic profile)"
investigator: "railforce sample"             # who is responsible for this case
notes: >-                                     # free text, copied into the report
  Leading wheelset's wheels: a synthetic worn profile (thin flange, hollow tread) standing in
  for a measurement; the other wheels new. Compare with dpkr2-defect-new.yaml.
vehicle:
  preset: dpkr2                               # configs/vehicles/dpkr2.yaml (every value has its source)
track:
  gauge: "1520 mm"                            # nominal track gauge
  flange_clearance: {left: "7 mm", right: "7 mm"}   # nominal gap (the article's); with profile contact the profiles decide where the flange touches
  rail_lateral_stiffness: "30 MN/m"           # how hard the rail pushes back once the flange touches it
  rail_lateral_damping: "30 kN s/m"           # damping of that contact
  irregularities:
    - type: defect                            # one isolated defect on otherwise ideal track (no run-in)
      shape: cosine                           # raised-cosine bump: the track moves aside and back
      plane: lateral                          # alignment (horizontal)
      rail: both                              # both rails shifted together (the gauge stays)
      amplitude: "16 mm"                      # peak lateral shift, + to the left
      length: "12 m"                          # the whole defect, from 34 m to 46 m
      position: "40 m"                        # its centre, measured from the leading wheelset's start
speed: "30 m/s"                               # constant running speed (108 km/h)
distance: "120 m"                             # how far the car runs; a defect has no run-in, results count from 0 m
contact:
  model: profile                              # contact points, angles and ellipses from the profiles below
  profiles:
    wheel: GOST-10791-new                     # every wheel: the new 1520 mm wheel (shipped, built from GOST 10791)
    wheels:                                   # per-wheel overrides: the leading wheelset, as if measured
      ws1.left: profiles/GOST-10791-worn.csv  # synthetic worn wheel (thin flange Sd 27 mm, 2 mm hollow), samples/profiles/
      ws1.right: profiles/GOST-10791-worn.csv # the same profile, mirrored by railforce for the right wheel
    rail: R65                                 # both rails (shipped, built from GOST R 51685)
    inclination: "1:20"                       # rail cant toward the track's centre
    back_to_back: "1440 mm"                   # between the wheels' inner faces
  creep_law: kalker                           # f11 = G a b C11, f22 = G a b C22 at each contact point
  kalker_reduction: 1.0                       # 1: Kalker's full coefficients (try 0.5 for "half Kalker")
  saturation: polach                          # the creep force approaches mu Q smoothly, never above
  # hertz: young_modulus "210 GPa" and poisson_ratio 0.28 (usual steel values) by default;
  # the curvatures of the ellipse come from the profiles at each contact point
  friction_tread: 0.25                        # mu of the saturation
  friction_flange: 0.30
solver:
  method: dopri5                              # adaptive Runge-Kutta with error control
  rtol: 1.0e-6                                # relative tolerance
  atol: 1.0e-9                                # absolute tolerance (m, m/s, rad)
  max_step: "2 ms"                            # largest step the integrator may take
  output_step: "2 ms"                         # spacing of the written histories (500 Hz)
output:
  histories: true                             # write histories.csv beside summary.json
