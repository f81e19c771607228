hds: 1
name: stepped-part-on-two-pins
description: >-
  A part with a stepped underside (10 mm step) placed on two separately placed pins of
  different height, and pushed left until its step face rests against the tall pin.
scene:
  fixed:
    - name: tall-pin
      vertices: [[-0.028, -0.04], [-0.02, -0.04], [-0.02, 0.0], [-0.028, 0.0]]
    - name: short-pin
      vertices: [[0.02, -0.04], [0.028, -0.04], [0.028, -0.01], [0.02, -0.01]]
  moving:
    name: bracket
    vertices: [[-0.035, 0.0], [-0.019, 0.0], [-0.019, -0.01], [0.035, -0.01], [0.035, 0.01],
               [-0.035, 0.01]]
  start:
    pose: {x_m: 0.01, y_m: 0.03}
  goal:
    pose: {x_m: -0.001, y_m: 0.0, theta_deg: 0}   # on both pins, step face on the tall pin
demonstrations:
  # straight down onto both pins, then slide left into the tall pin
  - name: down-then-left
    waypoints:
      - {x_m: 0.01, y_m: 0.03}
      - {x_m: 0.01, y_m: -0.0025, speed_m_s: 0.03, force_n: 4}
      - {x_m: -0.0035, y_m: -0.0025, speed_m_s: 0.01, force_n: 4}
  # tilted 4 degrees: onto the tall pin first, rotate down onto the short one, slide left
  - name: tall-pin-first
    waypoints:
      - {x_m: 0.01, y_m: 0.03, theta_deg: 4}
      - {x_m: 0.01, y_m: -0.001, theta_deg: 4, speed_m_s: 0.03, force_n: 3}
      - {x_m: 0.01, y_m: -0.0025, theta_deg: 0, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0035, y_m: -0.0025, speed_m_s: 0.01, force_n: 4}
