hds: 1
name: peg-in-chamfered-slot
description: >-
  A rectangular peg inserted into a slot with chamfered edges; 1 mm clearance each side.
scene:
  fixed:
    - name: plate
      # the slot is 20 mm wide and 30 mm deep, with 5 mm chamfers at its mouth
      vertices: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.0], [0.015, 0.0], [0.01, -0.005],
                 [0.01, -0.03], [-0.01, -0.03], [-0.01, -0.005], [-0.015, 0.0], [-0.1, 0.0]]
  moving:
    name: peg
    vertices: [[-0.009, -0.03], [0.009, -0.03], [0.009, 0.03], [-0.009, 0.03]]
  start:
    pose: {x_m: 0.0035, y_m: 0.05}
  goal:
    contacts: [[A, '6'], [B, '6']]   # the peg's bottom face on the slot's bottom
demonstrations:
  # onto the chamfer, slide down it and the slot's right wall (pushing right), then along
  # the bottom to the middle: always in contact
  - name: chamfer-then-wall
    waypoints:
      - {x_m: 0.0035, y_m: 0.05}
      - {x_m: 0.0035, y_m: 0.027, speed_m_s: 0.03, force_n: 3}
      - {x_m: 0.0013, y_m: 0.015, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0013, y_m: -0.003, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.005, force_n: 3}
  - name: tilted-entry
    waypoints:
      - {x_m: 0.0035, y_m: 0.05, theta_deg: 4}
      - {x_m: 0.0035, y_m: 0.028, theta_deg: 4, speed_m_s: 0.03, force_n: 3}
      - {x_m: 0.0013, y_m: 0.015, theta_deg: 0, speed_m_s: 0.008, force_n: 3}
      - {x_m: 0.0013, y_m: -0.003, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.005, force_n: 3}
