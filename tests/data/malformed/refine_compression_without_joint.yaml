hds: 1
name: refine-compression-without-joint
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
refine:
  - {channel: compression, bands_m: [0.01]}
