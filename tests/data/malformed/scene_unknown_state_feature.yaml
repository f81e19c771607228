hds: 1
name: unknown-state-feature
scene:
  fixed:
    - name: floor
      vertices: [[-0.2, -0.05], [0.2, -0.05], [0.2, 0.0], [-0.2, 0.0]]
  moving:
    vertices: [[-0.02, -0.015], [0.02, -0.015], [0.02, 0.015], [-0.02, 0.015]]
  start:
    pose: {x_m: 0.0, y_m: 0.05}
  goal:
    contacts: [[A, '3'], [B, '3']]
states:
  - {id: 1, contacts: [], dof: 3}
  - {id: 2, contacts: [[A, '3'], [Z, '3']], dof: 1}
transitions: [[1, 2]]
start: 1
goal: 2
