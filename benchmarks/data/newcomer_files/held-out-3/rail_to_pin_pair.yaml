hds: 1
name: rail-to-pin-pair
description: >-
  A carrier slid along a rail, off its end against an end stop, then lowered down the stop so
  two notches in its underside drop over a pair of locating pins (1.5 mm clearance per side).
scene:
  fixed:
    - name: base
      # rail top y = 0.012 for x < -0.05; floor y = 0; pins 6 mm wide, 6 mm tall at x = -0.005 and 0.035;
      # end stop face at x = 0.05
      vertices: [[-0.12, -0.02], [0.07, -0.02], [0.07, 0.04], [0.05, 0.04], [0.05, 0.0],
                 [0.038, 0.0], [0.038, 0.006], [0.032, 0.006], [0.032, 0.0], [-0.002, 0.0],
                 [-0.002, 0.006], [-0.008, 0.006], [-0.008, 0.0], [-0.05, 0.0], [-0.05, 0.012],
                 [-0.12, 0.012]]
  moving:
    name: carrier
    # 70 mm x 20 mm, notches 9 mm wide, 8 mm deep at x = ±0.02; body origin at the middle of its bottom
    vertices: [[-0.035, 0.0], [-0.0245, 0.0], [-0.0245, 0.008], [-0.0155, 0.008], [-0.0155, 0.0],
               [0.0155, 0.0], [0.0155, 0.008], [0.0245, 0.008], [0.0245, 0.0], [0.035, 0.0],
               [0.035, 0.02], [-0.035, 0.02]]
  start:
    pose: {x_m: -0.08, y_m: 0.017}
  goal:
    pose: {x_m: 0.015, y_m: 0.0, theta_deg: 0}   # on the floor, pins in the notches, against the stop
demonstrations:
  - name: rail-stop-drop
    waypoints:
      - {x_m: -0.08, y_m: 0.017}
      - {x_m: -0.08, y_m: 0.0095, speed_m_s: 0.02, force_n: 3}      # onto the rail, 2.5 mm below its top
      - {x_m: 0.018, y_m: 0.0095, speed_m_s: 0.03, force_n: 3}      # slide along it, off its end, into the stop
      - {x_m: 0.017, y_m: -0.003, speed_m_s: 0.01, force_n: 4}      # down the stop onto the pins and the floor
  - name: rail-then-drop-free
    waypoints:
      - {x_m: -0.08, y_m: 0.017}
      - {x_m: -0.08, y_m: 0.0095, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.015, y_m: 0.0095, speed_m_s: 0.03, force_n: 3}      # slide along the rail to above the pins
      - {x_m: 0.015, y_m: -0.003, speed_m_s: 0.01, force_n: 4}      # straight down onto them
  - name: stop-first
    waypoints:
      - {x_m: -0.08, y_m: 0.017}
      - {x_m: 0.018, y_m: 0.017, speed_m_s: 0.04, force_n: 3}       # over the rail and pins to the stop
      - {x_m: 0.017, y_m: -0.003, speed_m_s: 0.01, force_n: 4}
