hds: 1
name: t-peg-in-t-slot
description: A T-shaped peg lowered into a T-shaped slot; 1 mm clearance each side.
scene:
  fixed:
    - name: block
      vertices: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.0], [0.016, 0.0], [0.016, -0.01],
                 [0.006, -0.01], [0.006, -0.04], [-0.006, -0.04], [-0.006, -0.01],
                 [-0.016, -0.01], [-0.016, 0.0], [-0.1, 0.0]]
  moving:
    name: tee
    vertices: [[-0.005, -0.029], [0.005, -0.029], [0.005, 0.0], [0.015, 0.0], [0.015, 0.01],
               [-0.015, 0.01], [-0.015, 0.0], [-0.005, 0.0]]
  start:
    pose: {x_m: 0.0, y_m: 0.05}
  goal:
    pose: {x_m: 0.0, y_m: -0.01}
demonstrations:
  - name: straight-in
    waypoints:
      - {x_m: 0.0, y_m: 0.05}
      - {x_m: 0.0, y_m: -0.012, speed_m_s: 0.02, force_n: 3}
  - name: off-centre
    waypoints:
      - {x_m: 0.0, y_m: 0.05}
      - {x_m: 0.0008, y_m: 0.02, speed_m_s: 0.03}
      - {x_m: 0.0008, y_m: -0.012, speed_m_s: 0.02, force_n: 3}
