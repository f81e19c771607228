hds: 1
name: through-gap-into-seat
description: >-
  A 20 x 10 mm block pushed down through a 24 mm gap between two separately placed blocks,
  then along the floor and into a 22 mm wide, 4 mm deep seat off to the right.
scene:
  fixed:
    - name: floor
      vertices: [[-0.06, -0.02], [0.06, -0.02], [0.06, 0.0], [0.038, 0.0], [0.038, -0.004],
                 [0.016, -0.004], [0.016, 0.0], [-0.06, 0.0]]
    - name: left-block
      vertices: [[-0.05, 0.03], [-0.012, 0.03], [-0.012, 0.05], [-0.05, 0.05]]
    - name: right-block
      vertices: [[0.012, 0.03], [0.05, 0.03], [0.05, 0.05], [0.012, 0.05]]
  moving:
    name: block
    vertices: [[-0.01, -0.005], [0.01, -0.005], [0.01, 0.005], [-0.01, 0.005]]
  start:
    pose: {x_m: 0.0, y_m: 0.08}
  goal:
    pose: {x_m: 0.027, y_m: 0.001, theta_deg: 0}   # in the seat
demonstrations:
  # into the gap, onto the left block's face, down it and out onto the floor, along the floor
  # to above the seat, down into it
  - name: left-face
    waypoints:
      - {x_m: 0.0, y_m: 0.08}
      - {x_m: 0.0, y_m: 0.045, speed_m_s: 0.03}
      - {x_m: -0.0045, y_m: 0.045, speed_m_s: 0.01, force_n: 3}
      - {x_m: -0.0045, y_m: 0.002, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.027, y_m: 0.002, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.027, y_m: -0.002, speed_m_s: 0.01, force_n: 3}
  - name: right-face
    waypoints:
      - {x_m: 0.0, y_m: 0.08}
      - {x_m: 0.0, y_m: 0.045, speed_m_s: 0.03}
      - {x_m: 0.0045, y_m: 0.045, speed_m_s: 0.01, force_n: 3}
      - {x_m: 0.0045, y_m: 0.002, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.027, y_m: 0.002, speed_m_s: 0.02, force_n: 3}
      - {x_m: 0.027, y_m: -0.002, speed_m_s: 0.01, force_n: 3}
