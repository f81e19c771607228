hds: 1
name: block-in-deep-channel
description: >-
  A 20 x 70 mm block inserted 60 mm deep into a 22 mm wide U-channel (1 mm clearance per side).
scene:
  fixed:
    - name: channel
      vertices: [[-0.03, -0.07], [0.03, -0.07], [0.03, 0.0], [0.011, 0.0], [0.011, -0.06],
                 [-0.011, -0.06], [-0.011, 0.0], [-0.03, 0.0]]
  moving:
    name: block
    vertices: [[-0.01, -0.035], [0.01, -0.035], [0.01, 0.035], [-0.01, 0.035]]
  start:
    pose: {x_m: 0.0, y_m: 0.05}
  goal:
    contacts: [[A, '5'], [B, '5']]   # the block's end flat on the channel bottom
demonstrations:
  - name: right-wall
    waypoints:
      - {x_m: 0.0, y_m: 0.05}
      - {x_m: 0.0, y_m: 0.03, speed_m_s: 0.03}
      - {x_m: 0.0035, y_m: 0.03, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0035, y_m: -0.028, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.0, y_m: -0.028, speed_m_s: 0.005, force_n: 3}
  - name: left-wall
    waypoints:
      - {x_m: 0.0, y_m: 0.05}
      - {x_m: 0.0, y_m: 0.03, speed_m_s: 0.03}
      - {x_m: -0.0035, y_m: 0.03, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0035, y_m: -0.028, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.0, y_m: -0.028, speed_m_s: 0.005, force_n: 3}
