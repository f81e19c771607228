# Written by: hds discover wall_then_pocket.yaml --budget-s 120 --seed 0 (a task file written from the docs alone by a newcomer: its slide along the face and over the pocket edge is a route the contact-driven DEC fails, its drop from above the pocket one it completes)
# 33 refined states of 32 formations, 75 transitions in 122 s simulated (7.9 s wall), in contact 66 % of the time
# coverage (simulated s: formations): 20: 8, 41: 16, 61: 21, 81: 27, 102: 28, 122: 33
hds: 1
name: wall-then-pocket
description: 'A 20 mm x 10 mm block pressed against a plate''s face and pushed along it until it drops into a pocket in that face (22 mm wide, 2 mm clearance, 6 mm deep), then pushed into the pocket''s far corner.

  '
scene:
  fixed:
  - vertices:
    - [-0.07, -0.02]
    - [0.04, -0.02]
    - [0.04, 0.0]
    - [0.011, 0.0]
    - [0.011, -0.006]
    - [-0.011, -0.006]
    - [-0.011, 0.0]
    - [-0.07, 0.0]
    name: plate
  moving:
    vertices:
    - [-0.01, -0.005]
    - [0.01, -0.005]
    - [0.01, 0.005]
    - [-0.01, 0.005]
    name: block
  start:
    pose: {x_m: -0.045, y_m: 0.025}
  goal:
    pose: {x_m: 0.001, y_m: -0.001}
  variation: {placement_error_m: 0.001}
refine:
  - {channel: region, regions: {above-pocket: {x_m: [-0.003, 0.003], y_m: [0.0, 0.03]}}}
states:
  - {id: 1·elsewhere, label: free·elsewhere, contacts: [], dof: 3, bands: [elsewhere]}
  - {id: 2, contacts: [['7', A], ['7', B]], dof: 1}
  - {id: 3, contacts: [['7', A], [g, s1]], dof: 1}
  - {id: 4, contacts: [['6', A], ['7', A], [g, s1], [g, s4]], dof: 0}
  - {id: 5, label: goal, contacts: [['4', B], ['5', A], ['5', B], [d, s2], [e, s1], [e, s2]], dof: 0}
  - {id: 6, contacts: [['7', B]], dof: 2}
  - {id: 7, contacts: [['7', B], [h, s1]], dof: 1}
  - {id: 8, contacts: [[h, s1]], dof: 2}
  - {id: 1·above-pocket, label: free·above-pocket, contacts: [], dof: 3, bands: [above-pocket]}
  - {id: 9, contacts: [[d, s1]], dof: 2}
  - {id: 10, contacts: [['3', B], [d, s1]], dof: 1}
  - {id: 11, contacts: [['5', A], [d, s1]], dof: 1}
  - {id: 12, contacts: [['5', A]], dof: 2}
  - {id: 13, contacts: [['5', A], [g, s4]], dof: 1}
  - {id: 14, contacts: [[g, s4]], dof: 2}
  - {id: 15, contacts: [['7', A]], dof: 2}
  - {id: 16, contacts: [['7', A], ['8', A], [h, s1], [h, s4]], dof: 0}
  - {id: 17, contacts: [['4', B], [d, s2]], dof: 1}
  - {id: 18, contacts: [['3', A]], dof: 2}
  - {id: 19, contacts: [['3', A], [c, s1]], dof: 1}
  - {id: 20, contacts: [[c, s1]], dof: 2}
  - {id: 21, contacts: [[d, s2]], dof: 2}
  - {id: 22, contacts: [['5', B], [d, s2]], dof: 1}
  - {id: 23, contacts: [['3', B], ['4', B], [d, s1], [d, s2]], dof: 0}
  - {id: 24, contacts: [['3', A], ['4', A], [d, s1], [d, s4]], dof: 0}
  - {id: 25, contacts: [['3', A], ['3', B]], dof: 1}
  - {id: 26, contacts: [['3', B]], dof: 2}
  - {id: 27, contacts: [['6', B], ['7', A], ['7', B], [g, s1], [g, s2]], dof: 0}
  - {id: 28, contacts: [[g, s1]], dof: 2}
  - {id: 29, contacts: [['5', B]], dof: 2}
  - {id: 30, contacts: [['5', B], ['6', A]], dof: 1}
  - {id: 31, contacts: [['5', B], ['6', A], [g, s4]], dof: 0}
  - {id: 32, contacts: [['4', B], ['5', B], [d, s2], [e, s1], [e, s2]], dof: 0}
transitions:
  - [1·elsewhere, 2]
  - [2, 3]
  - [3, 4]
  - [4, 5]
  - [1·elsewhere, 6]
  - [6, 7]
  - [7, 8]
  - [3, 5]
  - [1·elsewhere, 3]
  - [3, 1·above-pocket]
  - [1·above-pocket, 9]
  - [9, 10]
  - [10, 9]
  - [9, 11]
  - [11, 12]
  - [12, 13]
  - [13, 14]
  - [14, 13]
  - [6, 1·elsewhere]
  - [2, 15]
  - [15, 1·elsewhere]
  - [1·elsewhere, 15]
  - [15, 8]
  - [1·elsewhere, 1·above-pocket]
  - [1·above-pocket, 5]
  - [1·elsewhere, 7]
  - [7, 6]
  - [6, 2]
  - [15, 16]
  - [16, 8]
  - [8, 1·elsewhere]
  - [1·elsewhere, 8]
  - [3, 17]
  - [17, 5]
  - [15, 9]
  - [9, 18]
  - [18, 19]
  - [19, 20]
  - [20, 19]
  - [19, 1·elsewhere]
  - [1·elsewhere, 18]
  - [18, 1·elsewhere]
  - [1·elsewhere, 9]
  - [10, 1·elsewhere]
  - [1·elsewhere, 21]
  - [21, 22]
  - [22, 1·above-pocket]
  - [1·above-pocket, 23]
  - [23, 1·above-pocket]
  - [1·above-pocket, 1·elsewhere]
  - [15, 3]
  - [1·elsewhere, 24]
  - [24, 18]
  - [18, 25]
  - [25, 26]
  - [26, 1·elsewhere]
  - [1·elsewhere, 26]
  - [1·above-pocket, 3]
  - [3, 21]
  - [21, 17]
  - [2, 27]
  - [27, 3]
  - [13, 12]
  - [12, 11]
  - [11, 9]
  - [1·elsewhere, 28]
  - [28, 3]
  - [22, 29]
  - [29, 30]
  - [30, 31]
  - [31, 5]
  - [5, 22]
  - [22, 5]
  - [5, 32]
  - [32, 5]
start: 1·elsewhere
goal: 5
demonstrations:
  - name: slide-then-drop
    waypoints:
      - {x_m: -0.045, y_m: 0.025}
      - {x_m: -0.045, y_m: 0.0025, speed_m_s: 0.03, force_n: 3.0}
      - {x_m: 0.0, y_m: 0.0025, speed_m_s: 0.02, force_n: 3.0}
      - {x_m: 0.0035, y_m: -0.0035, speed_m_s: 0.01, force_n: 4.0}
  - name: one-long-push
    waypoints:
      - {x_m: -0.045, y_m: 0.025}
      - {x_m: -0.045, y_m: 0.0025, speed_m_s: 0.03, force_n: 3.0}
      - {x_m: 0.0035, y_m: -0.0035, speed_m_s: 0.015, force_n: 4.0}
  - name: straight-in
    waypoints:
      - {x_m: -0.045, y_m: 0.025}
      - {x_m: 0.0, y_m: 0.012, speed_m_s: 0.04}
      - {x_m: 0.0, y_m: -0.0035, speed_m_s: 0.015, force_n: 3.0}
      - {x_m: 0.0035, y_m: -0.0035, speed_m_s: 0.01, force_n: 4.0}
dispositions:
  balanced: {}
  fast: {time: 10.0}
  reliable: {reliability: 10.0}
  short: {length: 10.0}
  familiar: {count: 10.0}
