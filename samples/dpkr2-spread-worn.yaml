# Wide-gauge derailment simulated (contact.model: climb, docs/climb.md 7.7): the DPKr-2 at
# 8 m/s in a 250 m curve with 40 mm cant; the inner (left) rail has spread toward the curve's
# centre by a raised cosine of 70 mm over 24 m (28-52 m). The leading wheelset is on the
# SYNTHETIC worn profile profiles/GOST-10791-worn.csv (flange 6 mm thinner, Sd 27 mm), the
# others on new GOST 10791 wheels. Compare dpkr2-spread-new.yaml (all wheels new), which
# holds on the same spread.
# Measured 2026-12-18 (railforce 0.9.0, 2-core machine): DERAILED by wheel drop, ws1 left
# (inner) wheel at x = 39.86 m, where the spread is 70.0 mm (its peak); verdict VIOLATED; the
# outer flange in contact at 60.5 deg from 13.96 m. About 2.5 minutes (19 835 steps).
# (0.8.0 shipped this at 78 mm, where 0.9.0's new wheelset drops too: docs/climb.md 7.7.)
# Run it:   railforce simulate samples/dpkr2-spread-worn.yaml --out out/spread-worn
#           railforce report out/spread-worn --out out/spread-worn.pdf
title: "DPKr-2 in a 250 m curve at 8 m/s, the inner rail spread 70 mm, leading wheelset worn"
investigator: "railforce sample"
notes: >-
  Wide-gauge derailment: in a tight curve the leading wheelset runs on its outer flange; where
  the inner rail has spread (a failed fastening: the rail moved 70 mm toward the curve's centre
  over 24 m), its inner wheel rides toward the outer edge of its tread. Leading wheelset on a
  synthetic worn profile (flange 6 mm thinner: Sd 27 mm), the other wheels new.
vehicle:
  preset: dpkr2                               # configs/vehicles/dpkr2.yaml (every value has its source)
track:
  gauge: "1520 mm"                            # nominal track gauge
  flange_clearance: {left: "7 mm", right: "7 mm"}  # nominal gap (the profiles decide where the flange touches)
  rail_lateral_stiffness: "30 MN/m"           # each rail head on this lateral spring (docs/climb.md 7.1)
  rail_lateral_damping: "30 kN s/m"           # and this damper; its mass: track.rail_lateral_mass, default 60 kg
  alignment:
    sections:
      - {type: tangent, length: "5 m"}        # straight track where the car starts
      - {type: transition, length: "15 m"}    # clothoid, cant 0 -> 40 mm (steeper than design limits: a warning)
      - {type: curve, length: "100 m", radius: "250 m", hand: left, cant: "40 mm"}  # left curve: the right rail is the outer one
  irregularities:
    - type: defect                            # the spread: one rail moved aside
      shape: cosine                           # raised cosine: out and back
      plane: lateral                          # alignment (horizontal)
      rail: left                              # the inner rail only: the gauge widens by the amplitude
      amplitude: "70 mm"                      # + moves the left rail left, toward the curve centre
      length: "24 m"                          # the whole defect, 28-52 m
      position: "40 m"                        # its centre
speed: "8 m/s"                                # 28.8 km/h
distance: "72 m"                              # the last wheelset passes the spread
contact:
  model: climb                                # elastic contact on the profiles, wheelsets free vertically: a wheel can climb or drop
  profiles:
    wheel: GOST-10791-new                     # every wheel new unless overridden
    wheels:                                   # per-wheel overrides: the leading wheelset worn
      ws1.left: profiles/GOST-10791-worn.csv  # synthetic worn wheel (thin flange, hollow tread)
      ws1.right: profiles/GOST-10791-worn.csv # mirrored by railforce for the right wheel
    rail: R65                                 # both rails
    inclination: "1:20"                       # rail cant toward the track centre
    back_to_back: "1440 mm"                   # between the wheels' inner faces
  creep_law: kalker                           # Kalker's coefficients at each contact point
  saturation: polach                          # the creep force approaches mu Q smoothly
  friction_tread: 0.30                        # mu on the tread
  friction_flange: 0.30                       # mu on the flange (Nadal's limit of Y/Q)
solver:
  rtol: 1.0e-5                                # the peaks equal rtol 1e-6 to 4 digits (docs/climb.md 7.3), at fewer steps
  max_step: "2 ms"                            # largest step the integrator may take
  output_step: "5 ms"                         # spacing of the written histories (200 Hz)
output:
  histories: true                             # write histories.csv (the report's cross-sections and the animation read it)
