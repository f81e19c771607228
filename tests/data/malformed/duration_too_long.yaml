hds: 1
name: toy
states:
  - {id: 2, contacts: [], dof: 3}
  - {id: 5, contacts: [[a, 7]], dof: 2}
  - {id: 1, contacts: [[a, 7], [b, 3]], dof: 0}
transitions:
  - [2, 5]
  - [5, 1]
start: 2
goal: 1
demonstrations:
  - {name: d1, path: [2, 5, 1], durations: [1.0e+308, 1]}
dispositions:
  fast: {time: 10}
