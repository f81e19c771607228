hds: 1
name: no-scene
states:
  - {id: 1, contacts: [], dof: 3}
  - {id: 2, contacts: [[a, 1]], dof: 2}
transitions: [[1, 2]]
start: 1
goal: 2
demonstrations:
  - name: by-hand
    waypoints:
      - {x_m: 0.0, y_m: 0.1}
      - {x_m: 0.0, y_m: 0.0}
