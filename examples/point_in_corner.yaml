# A point pushed into the bottom-left corner of a walled room: the smallest task that exercises
# the whole hybrid dynamic system loop (see examples/run_point_among_walls.py).
hds: 1
name: point-in-corner
description: A point in a 1 x 1 m room, pushed into the bottom-left corner.
states:
  - {id: free, label: no contact, contacts: [], dof: 2}
  - {id: left, contacts: [[p, left]], dof: 1}
  - {id: bottom, contacts: [[p, bottom]], dof: 1}
  - {id: right, contacts: [[p, right]], dof: 1}
  - {id: top, contacts: [[p, top]], dof: 1}
  - {id: corner, label: bottom-left corner, contacts: [[p, left], [p, bottom]], dof: 0}
transitions:
  - [free, left]
  - [free, bottom]
  - [free, right]
  - [free, top]
  - [left, free]
  - [bottom, free]
  - [right, free]
  - [top, free]
  - [left, corner]
  - [bottom, corner]
start: free
goal: corner
demonstrations:
  - {name: along-left-1, path: [free, left, corner], durations: [0.5, 0.8]}
  - {name: along-left-2, path: [free, left, corner], durations: [0.6, 0.9]}
  - {name: along-bottom, path: [free, bottom, corner], durations: [0.7, 1.0]}
dispositions:
  balanced: {}
  fast: {time: 10}
