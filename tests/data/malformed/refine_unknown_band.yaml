hds: 1
name: refine-unknown-band
refine:
  - {channel: compression, bands_m: [0.015]}
states:
  - {id: "1·c0", contacts: [], dof: 3, bands: [c0]}
  - {id: "2·c1", contacts: [[a, 1]], dof: 2, bands: [C1]}
transitions: [["1·c0", "2·c1"]]
start: "1·c0"
goal: "2·c1"
