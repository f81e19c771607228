# Written by: hds discover source.yaml --budget-s 120 --seed 0 (source.yaml: examples/block_in_corner.yaml with the twist-slam demonstration added)
# 13 formations, 35 transitions in 125 s simulated (6.1 s wall), in contact 55 % of the time
# coverage (simulated s: formations): 21: 6, 42: 8, 63: 8, 84: 9, 104: 10, 125: 13
hds: 1
name: block-in-corner
description: 'block-in-corner with a deliberately poor demonstration (''twist-slam'': turned 35° on the way and slammed into the corner at 0.12 m/s, the quickest route and the least repeatable).'
scene:
  fixed:
  - vertices:
    - [-0.15, -0.02]
    - [0.06, -0.02]
    - [0.06, 0.1]
    - [0.04, 0.1]
    - [0.04, 0.0]
    - [-0.15, 0.0]
    name: corner
  moving:
    vertices:
    - [-0.02, -0.015]
    - [0.02, -0.015]
    - [0.02, 0.015]
    - [-0.02, 0.015]
    name: block
  start:
    pose: {x_m: -0.06, y_m: 0.05, theta_deg: 0.0}
  goal:
    pose: {x_m: 0.02, y_m: 0.015, theta_deg: 0.0}
states:
  - {id: 1, label: free, contacts: [], dof: 3}
  - {id: 2, contacts: [['5', A], ['5', B]], dof: 1}
  - {id: 3, label: goal, contacts: [['4', B], ['4', C], ['5', A], ['5', B], [e, s1], [e, s2]], dof: 0}
  - {id: 4, contacts: [['5', B]], dof: 2}
  - {id: 5, contacts: [['5', A]], dof: 2}
  - {id: 6, contacts: [['4', B], ['4', C]], dof: 1}
  - {id: 7, contacts: [[f, s1]], dof: 2}
  - {id: 8, contacts: [['4', B]], dof: 2}
  - {id: 9, contacts: [['5', B], [f, s1]], dof: 1}
  - {id: 10, contacts: [['4', C]], dof: 2}
  - {id: 11, contacts: [['4', B], [d, s2]], dof: 1}
  - {id: 12, contacts: [[d, s1]], dof: 2}
  - {id: 13, contacts: [['3', B], [d, s1]], dof: 1}
transitions:
  - [1, 2]
  - [2, 3]
  - [1, 4]
  - [1, 5]
  - [5, 2]
  - [2, 5]
  - [2, 4]
  - [4, 5]
  - [1, 6]
  - [6, 3]
  - [5, 1]
  - [1, 7]
  - [1, 8]
  - [5, 7]
  - [1, 3]
  - [4, 2]
  - [5, 4]
  - [4, 1]
  - [2, 7]
  - [7, 5]
  - [7, 9]
  - [9, 4]
  - [4, 3]
  - [7, 1]
  - [1, 10]
  - [6, 10]
  - [10, 3]
  - [8, 11]
  - [11, 8]
  - [8, 1]
  - [1, 12]
  - [12, 1]
  - [12, 13]
  - [10, 6]
  - [6, 8]
start: 1
goal: 3
demonstrations:
  - name: down-then-slide
    waypoints:
      - {x_m: -0.06, y_m: 0.05}
      - {x_m: -0.06, y_m: 0.012, speed_m_s: 0.03, force_n: 4.0}
      - {x_m: 0.025, y_m: 0.012, speed_m_s: 0.02, force_n: 4.0}
  - name: wall-first
    waypoints:
      - {x_m: -0.06, y_m: 0.05}
      - {x_m: 0.025, y_m: 0.05, speed_m_s: 0.03, force_n: 4.0}
      - {x_m: 0.025, y_m: 0.012, speed_m_s: 0.02, force_n: 4.0}
  - name: tilted-touch
    waypoints:
      - {x_m: -0.06, y_m: 0.05, theta_deg: 15.0}
      - {x_m: -0.06, y_m: 0.017, theta_deg: 15.0, speed_m_s: 0.03, force_n: 3.0}
      - {x_m: -0.06, y_m: 0.013, theta_deg: 0.0, speed_m_s: 0.01, force_n: 3.0}
      - {x_m: 0.025, y_m: 0.012, speed_m_s: 0.02, force_n: 4.0}
  - name: twist-slam
    waypoints:
      - {x_m: -0.06, y_m: 0.05}
      - {x_m: -0.03, y_m: 0.05, theta_deg: 35.0, speed_m_s: 0.1, force_n: 1.0}
      - {x_m: 0.0213, y_m: 0.0163, theta_deg: 0.0, speed_m_s: 0.12, force_n: 1.0}
dispositions:
  balanced: {}
  fast: {time: 10.0}
  reliable: {reliability: 10.0}
  short: {length: 10.0}
  familiar: {count: 10.0}
