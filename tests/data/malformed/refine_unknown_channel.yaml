hds: 1
name: refine-unknown-channel
states:
  - {id: 1, contacts: [], dof: 3}
  - {id: 2, contacts: [[a, 1]], dof: 2}
transitions: [[1, 2]]
start: 1
goal: 2
refine:
  - {channel: compresion, bands_m: [0.015]}
