hds: 1
name: chamfered-peg
description: >-
  A 10 mm square-ended peg (30 mm long) into a 10.4 mm hole, 15 mm deep, with 2.5 mm x 45 deg
  chamfers at its mouth: 0.2 mm clearance per side.
scene:
  fixed:
    - name: plate
      # a-j, edges 1-10: 4 the right chamfer (d -> e), 5 the right wall, 6 the hole's bottom,
      # 7 the left wall, 8 the left chamfer
      vertices: [[-0.05, -0.03], [0.05, -0.03], [0.05, 0.0], [0.0077, 0.0], [0.0052, -0.0025],
                 [0.0052, -0.015], [-0.0052, -0.015], [-0.0052, -0.0025], [-0.0077, 0.0],
                 [-0.05, 0.0]]
  moving:
    name: peg
    # A bottom-left, B bottom-right; s1 the peg's end face
    vertices: [[-0.005, -0.015], [0.005, -0.015], [0.005, 0.015], [-0.005, 0.015]]
  start:
    pose: {x_m: 0.02, y_m: 0.05, theta_deg: 0}
  goal:
    contacts: [[A, '6'], [B, '6']]   # the peg's end face on the hole's bottom
demonstrations:
  # 1.5 mm right of the axis: the right corner lands on the right chamfer, slide down it onto
  # the right wall, down the wall (0.3 mm beyond it) into the bottom, then to the middle
  - name: right-chamfer-wall
    waypoints:
      - {x_m: 0.02, y_m: 0.05}
      - {x_m: 0.0015, y_m: 0.025, speed_m_s: 0.03}
      - {x_m: 0.0015, y_m: 0.012, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0005, y_m: 0.0105, speed_m_s: 0.005, force_n: 3}
      - {x_m: 0.0005, y_m: -0.003, speed_m_s: 0.008, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.004, force_n: 3}
  # the same, tilted 3 deg onto the chamfer, turned upright on it before the wall
  - name: tilted-right-chamfer
    waypoints:
      - {x_m: 0.02, y_m: 0.05, theta_deg: 3}
      - {x_m: 0.0015, y_m: 0.025, theta_deg: 3, speed_m_s: 0.03}
      - {x_m: 0.0015, y_m: 0.0125, theta_deg: 3, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0005, y_m: 0.0105, theta_deg: 0, speed_m_s: 0.004, force_n: 3}
      - {x_m: 0.0005, y_m: -0.003, speed_m_s: 0.008, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.004, force_n: 3}
  # overshot to the left: the left corner on the left chamfer, down the left wall
  - name: left-chamfer-wall
    waypoints:
      - {x_m: 0.02, y_m: 0.05}
      - {x_m: -0.0015, y_m: 0.025, speed_m_s: 0.03}
      - {x_m: -0.0015, y_m: 0.012, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0005, y_m: 0.0105, speed_m_s: 0.005, force_n: 3}
      - {x_m: -0.0005, y_m: -0.003, speed_m_s: 0.008, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.004, force_n: 3}
