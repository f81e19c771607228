hds: 1
name: no-start
scene:
  fixed:
    - name: wall
      vertices: [[0.0, 0.0], [0.1, 0.0], [0.1, 0.1], [0.0, 0.1]]
  moving:
    vertices: [[-0.01, -0.01], [0.01, -0.01], [0.01, 0.01], [-0.01, 0.01]]
  goal:
    pose: {x_m: 0.2, y_m: 0.05}
