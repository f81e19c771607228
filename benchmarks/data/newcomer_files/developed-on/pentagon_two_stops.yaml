hds: 1
name: pentagon-two-stops
description: >-
  An irregular pentagonal bracket (46 mm across) pushed down until its two lower faces seat
  on the top inner corners of two separate stop blocks at once (an asymmetric V seat).
scene:
  fixed:
    - name: left-stop          # vertices a-d, edges 1-4; corner c is the seat's left stop
      vertices: [[-0.030, -0.030], [-0.010, -0.030], [-0.010, -0.012], [-0.030, -0.012]]
    - name: right-stop         # vertices e-h, edges 5-8; corner h is the seat's right stop
      vertices: [[0.013, -0.030], [0.033, -0.030], [0.033, -0.011], [0.013, -0.011]]
  moving:
    name: pentagon
    # A is the bottom tip; s5 (E->A) is the lower-left face, s1 (A->B) the lower-right face
    vertices: [[0.002, -0.020], [0.024, -0.002], [0.014, 0.020], [-0.016, 0.018],
               [-0.022, -0.004]]
  start:
    pose: {x_m: -0.045, y_m: 0.045, theta_deg: 0}
  goal:
    contacts: [[c, s5], [h, s1]]   # both stop corners on the two lower faces
demonstrations:
  # over the seat, straight down, pressing 3 mm below the seat
  - name: straight-down
    waypoints:
      - {x_m: -0.045, y_m: 0.045}
      - {x_m: 0.0, y_m: 0.015, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.01, force_n: 4}
  # come down a little left: the lower-left face lands on the left stop first, then slide
  # right along it (pressed down) into the right stop
  - name: left-stop-first
    waypoints:
      - {x_m: -0.045, y_m: 0.045}
      - {x_m: -0.004, y_m: 0.015, speed_m_s: 0.03}
      - {x_m: -0.004, y_m: -0.003, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.003, y_m: -0.004, speed_m_s: 0.005, force_n: 4}
  # tilted 8 deg, touch the right stop, then turn level while pressing down
  - name: tilted-then-level
    waypoints:
      - {x_m: -0.045, y_m: 0.045, theta_deg: 8}
      - {x_m: 0.002, y_m: 0.015, theta_deg: 8, speed_m_s: 0.03}
      - {x_m: 0.002, y_m: 0.001, theta_deg: 8, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, theta_deg: 0, speed_m_s: 0.005, force_n: 4}
