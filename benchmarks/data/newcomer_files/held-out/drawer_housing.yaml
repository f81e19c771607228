hds: 1
name: drawer-housing
description: >-
  A drawer with a front flange slid into a C-shaped housing open to the left until the flange
  seats on the housing's front face; 2 mm clearance above and below the drawer's body.
scene:
  fixed:
    - name: housing
      # cavity 20 mm high (y = -10..10 mm), 70 mm deep, 2 mm chamfers at its mouth (x = 0)
      vertices: [[0.0, -0.03], [0.08, -0.03], [0.08, 0.03], [0.0, 0.03], [0.0, 0.012],
                 [0.002, 0.01], [0.07, 0.01], [0.07, -0.01], [0.002, -0.01], [0.0, -0.012]]
  moving:
    name: drawer
    # body 60 x 16 mm, flange 4 mm thick and 40 mm high at its left end
    vertices: [[-0.034, -0.02], [-0.03, -0.02], [-0.03, -0.008], [0.03, -0.008], [0.03, 0.008],
               [-0.03, 0.008], [-0.03, 0.02], [-0.034, 0.02]]
  start:
    pose: {x_m: -0.06, y_m: 0.0}
  goal:
    # flange on the front face; the body may lie on the cavity's floor or ceiling (y = -/+2 mm)
    pose: {x_m: 0.03, y_m: 0.0}
    tolerance_m: 0.0025
demonstrations:
  # into the mouth just above the floor, lay the body on the cavity floor, slide home
  - name: on-the-floor
    waypoints:
      - {x_m: -0.06, y_m: 0.0}                                     # where it starts
      - {x_m: -0.045, y_m: -0.001, speed_m_s: 0.03}                # in front of the mouth
      - {x_m: -0.01, y_m: -0.005, speed_m_s: 0.015, force_n: 4}    # in, settling onto the floor (3 mm below)
      - {x_m: 0.033, y_m: -0.005, speed_m_s: 0.015, force_n: 5}    # slide until the flange seats
  # the same along the cavity's ceiling
  - name: on-the-ceiling
    waypoints:
      - {x_m: -0.06, y_m: 0.0}
      - {x_m: -0.045, y_m: 0.001, speed_m_s: 0.03}
      - {x_m: -0.01, y_m: 0.005, speed_m_s: 0.015, force_n: 4}
      - {x_m: 0.033, y_m: 0.005, speed_m_s: 0.015, force_n: 5}
  # a slightly tilted entry: the body's nose touches the lower chamfer, levels out on the floor
  - name: tilted-entry
    waypoints:
      - {x_m: -0.06, y_m: 0.0, theta_deg: -3}
      - {x_m: -0.04, y_m: -0.002, theta_deg: -3, speed_m_s: 0.03}
      - {x_m: -0.02, y_m: -0.004, theta_deg: 0, speed_m_s: 0.01, force_n: 4}
      - {x_m: 0.033, y_m: -0.005, speed_m_s: 0.015, force_n: 5}
