hds: 1
name: no-cascade
scene:
  fixed:
    - name: wall
      vertices: [[0.0, 0.0], [0.1, 0.1], [0.1, 0.0], [0.0, 0.1]]
  moving:
    vertices: [[-0.01, -0.01], [0.01, -0.01], [0.01, 0.01], [-0.01, 0.01]]
  start:
    pose: {x_m: 0.3, y_m: 0.3}
  goal:
    pose: {x_m: 0.2, y_m: 0.05}
demonstrations:
  - name: a
    waypoints:
      - {x_m: 0.3, y_m: 0.3}
      - {x_m: 0.2, y_m: 0.3}
  - name: b
    waypoints:
      - {x_m: 0.3, y_m: 0.3}
      - {x_m: 0.2, y_m: 0.3}
