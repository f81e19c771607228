hds: 1
name: tongue-groove
description: >-
  A plate with a tongue on its right edge slid along a floor into an upright bracket, the tongue
  entering a chamfered groove (2 mm clearance above and below) until the plate's shoulders seat
  on the bracket's face.
scene:
  fixed:
    - name: bracket
      # floor y = 0; upright face at x = 40 mm; groove y = 8..16 mm, 10 mm deep, 1.5 mm chamfers
      vertices: [[-0.12, -0.02], [0.06, -0.02], [0.06, 0.06], [0.04, 0.06], [0.04, 0.0175],
                 [0.0415, 0.016], [0.05, 0.016], [0.05, 0.008], [0.0415, 0.008], [0.04, 0.0065],
                 [0.04, 0.0], [-0.12, 0.0]]
  moving:
    name: plate
    # plate 40 x 24 mm; tongue 8 mm long, 4 mm high, centred on its right edge
    vertices: [[-0.02, -0.012], [0.02, -0.012], [0.02, -0.002], [0.028, -0.002], [0.028, 0.002],
               [0.02, 0.002], [0.02, 0.012], [-0.02, 0.012]]
  start:
    pose: {x_m: -0.05, y_m: 0.04}
  goal:
    pose: {x_m: 0.02, y_m: 0.012}    # on the floor, shoulders on the face, tongue in the groove
demonstrations:
  # down onto the floor, slide right: the tongue finds the groove at the floor's height
  - name: along-the-floor
    waypoints:
      - {x_m: -0.05, y_m: 0.04}                                  # where it starts
      - {x_m: -0.05, y_m: 0.009, speed_m_s: 0.03, force_n: 4}    # onto the floor, 3 mm below: press
      - {x_m: 0.023, y_m: 0.009, speed_m_s: 0.015, force_n: 5}   # slide home (3 mm beyond the face)
  # tongue into the groove first, a little above the floor, then down onto it and home
  - name: tongue-first
    waypoints:
      - {x_m: -0.05, y_m: 0.04}
      - {x_m: 0.0, y_m: 0.013, speed_m_s: 0.03}                  # in line with the groove, 1 mm above the floor
      - {x_m: 0.014, y_m: 0.013, speed_m_s: 0.01}                # tongue into the groove
      - {x_m: 0.014, y_m: 0.009, speed_m_s: 0.01, force_n: 4}    # down onto the floor
      - {x_m: 0.023, y_m: 0.009, speed_m_s: 0.01, force_n: 5}    # home
