hds: 1
name: inside
scene:
  fixed:
    - name: floor
      vertices: [[-1.0e+30, -0.05], [0.2, -0.05], [0.2, 0.0], [-0.2, 0.0]]
  moving:
    vertices: [[-0.02, -0.015], [0.02, -0.015], [0.02, 0.015], [-0.02, 0.015]]
  start:
    pose: {x_m: 0.0, y_m: 0.01}
  goal:
    pose: {x_m: 0.0, y_m: 0.015}
