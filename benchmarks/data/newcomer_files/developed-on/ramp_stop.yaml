hds: 1
name: up-ramp-to-stop
description: >-
  A 30 x 15 mm block slid up a 15 degree ramp until its leading corner meets the vertical stop
  at the top of the ramp.
scene:
  fixed:
    - name: ramp
      # ramp surface y = tan(15 deg) x from x = -0.08 to 0.03, then a vertical stop wall
      vertices: [[-0.08, -0.04], [0.05, -0.04], [0.05, 0.05], [0.03, 0.05], [0.03, 0.00804],
                 [-0.08, -0.02144]]
  moving:
    name: block
    vertices: [[-0.015, -0.0075], [0.015, -0.0075], [0.015, 0.0075], [-0.015, 0.0075]]
  start:
    pose: {x_m: -0.04, y_m: 0.03, theta_deg: 15}
  goal:
    pose: {x_m: 0.0136, y_m: 0.0114, theta_deg: 15}   # flat on the ramp, corner B on the stop
demonstrations:
  # down onto the ramp, then slide up it into the stop
  - name: ramp-first
    waypoints:
      - {x_m: -0.04, y_m: 0.03, theta_deg: 15}
      - {x_m: -0.04, y_m: -0.0054, theta_deg: 15, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.0166, y_m: 0.0097, theta_deg: 15, speed_m_s: 0.02, force_n: 4}
  # across to the stop wall, then down it onto the ramp
  - name: stop-first
    waypoints:
      - {x_m: -0.04, y_m: 0.03, theta_deg: 15}
      - {x_m: 0.0161, y_m: 0.03, theta_deg: 15, speed_m_s: 0.03, force_n: 4}
      - {x_m: 0.0161, y_m: 0.0089, theta_deg: 15, speed_m_s: 0.02, force_n: 4}
