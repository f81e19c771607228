hds: 1
name: duplicate-label
scene:
  fixed:
    - name: floor
      vertices: [[-0.2, -0.05], [0.2, -0.05], [0.2, 0.0], [-0.2, 0.0]]
  moving:
    vertices: [[-0.02, -0.015], [0.02, -0.015], [0.02, 0.015], [-0.02, 0.015]]
    vertex_labels: [A, B, c, D]
  start:
    pose: {x_m: 0.0, y_m: 0.05}
  goal:
    pose: {x_m: 0.0, y_m: 0.015}
