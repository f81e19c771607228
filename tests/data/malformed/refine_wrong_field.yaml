hds: 1
name: refine-wrong-field
states:
  - {id: 1, contacts: [], dof: 3}
  - {id: 2, contacts: [[a, 1]], dof: 2}
transitions: [[1, 2]]
start: 1
goal: 2
refine:
  - {channel: theta, bands_m: [0.01]}
