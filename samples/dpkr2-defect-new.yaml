# A lateral cosine defect (16 mm over 12 m, both rails) at 30 m/s, every wheel a new GOST 10791
# wheel on R65 rails inclined 1:20: the reference for samples/dpkr2-defect-worn.yaml, which
# runs the same defect with the leading wheelset's wheels worn (issue 13, item 5; the comparison
# in docs/validation.md 1h). Contact from the profiles, Kalker + Polach at every contact point.
# Measured 2026-12-17 (railforce 0.7.0: the flange's spin, the wheelset rolling freely),
# maxima over the whole run: directing force (simulated flange force) ws1
# 73.48 kN, ws2 35.62, ws3 74.15, ws4 35.61 kN; raw Y/Q ws1 0.695; Y/Q over 2 m (EN 14363) ws1
# left 0.450, governing ws3 left 0.458
# against the limit 0.943 (Nadal at the profiles' 60 deg flank, mu 0.30);
# verdict SATISFIED (every criterion passes).
# Run it:   railforce simulate samples/dpkr2-defect-new.yaml --out out/dpkr2-defect-new
#           railforce report out/dpkr2-defect-new --out out/dpkr2-defect-new.pdf
title: "DPKr-2 on a 16 mm lateral defect at 30 m/s, new wheels (GOST 10791 on R65 1:20)"
investigator: "railforce sample"             # who is responsible for this case
notes: >-                                     # free text, copied into the report
  Reference run with new wheels for the worn-wheel sample (dpkr2-defect-worn.yaml): the same
  defect, speed and contact; only the leading wheelset's wheel profiles differ there.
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
