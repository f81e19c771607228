hds: 1
name: toy
states:
  - {id: 2, contacts: [], dof: 3}
  - {id: 1, contacts: [[a, 7]], dof: 2}
transitions:
  - [2, 1]
start: 2
goal: 1
demonstrations:
  - {name: ../../../x, path: [2, 1], durations: [1.0]}
