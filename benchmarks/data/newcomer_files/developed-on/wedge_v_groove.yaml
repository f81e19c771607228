hds: 1
name: wedge-v-groove
description: >-
  A 20 mm wide wedge with a 90 deg tip lowered into a 90 deg V-groove formed by the inclined
  faces of two separately placed blocks, 6 mm apart at the bottom of the V; seated, both tip
  faces lie flush on the V's faces and the tip hangs over the gap between the blocks.
scene:
  fixed:
    - name: left-block         # a-e, edges 1-5; edge 3 (c -> d) its inclined face, c its foot
      vertices: [[-0.04, -0.025], [-0.003, -0.025], [-0.003, -0.012], [-0.018, 0.003],
                 [-0.04, 0.003]]
    - name: right-block        # f-j, edges 6-10; edge 9 (i -> j) its inclined face, j its foot
      vertices: [[0.003, -0.025], [0.04, -0.025], [0.04, 0.003], [0.018, 0.003],
                 [0.003, -0.012]]
  moving:
    name: wedge
    # A the tip; s5 (E -> A) its left tip face, s1 (A -> B) its right tip face; E, B shoulders
    vertices: [[0.0, -0.015], [0.010, -0.005], [0.010, 0.015], [-0.010, 0.015],
               [-0.010, -0.005]]
  start:
    pose: {x_m: 0.03, y_m: 0.05, theta_deg: -10}
  goal:
    # seated flush: each V face's foot (c, j) on a tip face (the faces' other ends, E on 3 and
    # B on 9, touch too)
    contacts: [[c, s5], [j, s1]]
demonstrations:
  # level over the groove, straight down, pressing 3 mm below the seat
  - name: straight-down
    waypoints:
      - {x_m: 0.03, y_m: 0.05, theta_deg: -10}
      - {x_m: 0.0, y_m: 0.025, theta_deg: 0, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: -0.003, speed_m_s: 0.01, force_n: 4}
  # 1.5 mm right of the groove's axis: the right tip face lands flush on the right block's
  # face (about 1.5 mm above the seat), then slide down it (pressed on it) into the seat
  - name: right-face-first
    waypoints:
      - {x_m: 0.03, y_m: 0.05, theta_deg: -10}
      - {x_m: 0.0015, y_m: 0.025, theta_deg: 0, speed_m_s: 0.03}
      - {x_m: 0.0015, y_m: -0.0015, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0015, y_m: -0.0035, speed_m_s: 0.005, force_n: 4}
  # still turned -10 deg: the left tip face comes down on the left block's foot c first, then
  # the right shoulder B on the right face; turn level while pressing down
  - name: tilted-then-level
    waypoints:
      - {x_m: 0.03, y_m: 0.05, theta_deg: -10}
      - {x_m: 0.0, y_m: 0.025, theta_deg: -10, speed_m_s: 0.03}
      - {x_m: 0.0, y_m: 0.002, theta_deg: -10, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0, y_m: -0.003, theta_deg: 0, speed_m_s: 0.004, force_n: 4}
