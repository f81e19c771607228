# Written by: hds discover spindle --budget-s 300 --seed 0 --include demos/tilt-in-seed0.npz --include demos/steep-seed0.npz --include demos/wasteful-loop-seed0.npz --include demos/slide-in-seed0.npz --include demos/shallow-seed0.npz
# 45 formations, 100 transitions in 308 s simulated (19.0 s wall), in contact 51 % of the time
# coverage (simulated s: formations): 51: 26, 103: 27, 154: 32, 205: 41, 256: 45, 308: 45
hds: 1
name: spindle
description: 'Spindle insertion (paper 1): automaton discovered by exploration in simulation (hds discover spindle).'
task: spindle
scene:
  fixed:
  - vertices:
    - [-0.1, -0.012]
    - [-0.11, -0.012]
    - [-0.11, 0.012]
    - [-0.1, 0.012]
    - [-0.1, 0.06]
    - [-0.16, 0.06]
    - [-0.16, -0.06]
    - [-0.1, -0.06]
    vertex_labels: [a, b, c, d, e, f, g, h]
    edge_labels: ['1', '2', '3', '4', '5', '6', '7', '8']
    name: left
  - vertices:
    - [0.1, -0.06]
    - [0.16, -0.06]
    - [0.16, 0.06]
    - [0.1, 0.06]
    - [0.1, 0.012]
    - [0.11, 0.012]
    - [0.11, -0.012]
    - [0.1, -0.012]
    vertex_labels: [i, j, k, l, m, n, o, p]
    edge_labels: ['9', '10', '11', '12', '13', '14', '15', '16']
    name: right
  moving:
    vertices:
    - [-0.095, -0.008]
    - [0.095, -0.008]
    - [0.095, 0.008]
    - [-0.095, 0.008]
    vertex_labels: [A, B, C, D]
    edge_labels: [s1, s2, s3, s4]
    name: spindle
    mass_kg: 0.2
    compliant:
      vertices:
      - [-0.135, -0.007]
      - [-0.095, -0.007]
      - [-0.095, 0.007]
      - [-0.135, 0.007]
      vertex_labels: [P, Q, R, S]
      edge_labels: [p1, p2, p3, p4]
      name: plunger
      axis: [1.0, 0.0]
      stroke_m: 0.03
      stiffness_n_m: 200.0
      preload_n: 2.0
      damping_n_s_m: 2.0
      mass_kg: 0.03
  robot: {max_speed_m_s: 0.08, max_rate_rad_s: 0.8, max_force_n: 30.0, max_torque_nm: 3.0}
  start:
    pose: {x_m: 0.036815, y_m: 0.136291, theta_rad: 0.35}
  goal:
    contacts:
    - [P, '2']
    - [S, '2']
    - [B, '14']
    - [C, '14']
  thickness_m: 0.02
  friction: 0.5
  physics_dt_s: 0.0020833333333333333
  force_filter_s: 0.0
  contact_tolerance_m: 0.0002
  contact_stiffness_n_m: null
  variation:
    friction: [0.3, 0.7]
    placement_error_m: 0.001
    actuation_noise: 0.02
states:
  - {id: 1, label: free, contacts: [], dof: 3}
  - {id: 2, contacts: [['4', S]], dof: 2}
  - {id: 3, contacts: [['4', S], [d, p4]], dof: 1}
  - {id: 4, contacts: [['2', S], [d, p3]], dof: 1}
  - {id: 5, contacts: [[d, p3]], dof: 2}
  - {id: 6, contacts: [['2', S], ['4', D], [d, p3]], dof: 0}
  - {id: 7, contacts: [['2', S], ['4', D], [d, p3], [d, s4]], dof: 0}
  - {id: 8, contacts: [['2', S], ['4', D], [d, s4]], dof: 0}
  - {id: 9, contacts: [['2', S]], dof: 2}
  - {id: 10, contacts: [['2', P], ['2', S]], dof: 1}
  - {id: 11, label: goal, contacts: [['14', B], ['14', C], ['2', P], ['2', S]], dof: 1}
  - {id: 12, contacts: [['12', B], ['4', S], [d, p4]], dof: 0}
  - {id: 13, contacts: [['12', B], ['3', S], ['4', S], [d, p3], [d, p4]], dof: 0}
  - {id: 14, contacts: [['12', B]], dof: 2}
  - {id: 15, contacts: [['4', D], [d, p3]], dof: 1}
  - {id: 16, contacts: [['2', S], [d, s3]], dof: 1}
  - {id: 17, contacts: [['2', S], ['3', D], [d, s3]], dof: 0}
  - {id: 18, contacts: [['2', S], ['3', D], ['4', D], [d, s3], [d, s4]], dof: 0}
  - {id: 19, contacts: [['4', S], [l, s1]], dof: 1}
  - {id: 20, contacts: [[l, s1]], dof: 2}
  - {id: 21, contacts: [['2', S], ['4', D]], dof: 1}
  - {id: 22, contacts: [['3', S], ['4', S], [d, p3], [d, p4]], dof: 0}
  - {id: 23, contacts: [[k, s1]], dof: 2}
  - {id: 24, contacts: [[e, p4]], dof: 2}
  - {id: 25, contacts: [['5', P]], dof: 2}
  - {id: 26, contacts: [[e, p1]], dof: 2}
  - {id: 27, contacts: [[f, p1]], dof: 2}
  - {id: 28, contacts: [[a, p4]], dof: 2}
  - {id: 29, contacts: [['8', S]], dof: 2}
  - {id: 30, contacts: [[e, s1]], dof: 2}
  - {id: 31, contacts: [['5', A]], dof: 2}
  - {id: 32, contacts: [['5', A], [e, s1]], dof: 1}
  - {id: 33, contacts: [[f, s1]], dof: 2}
  - {id: 34, contacts: [[d, p3], [l, s1]], dof: 1}
  - {id: 35, contacts: [['2', S], [d, p3], [l, s1]], dof: 0}
  - {id: 36, contacts: [[l, s2]], dof: 2}
  - {id: 37, contacts: [['12', C]], dof: 2}
  - {id: 38, contacts: [['11', B]], dof: 2}
  - {id: 39, contacts: [['11', B], [e, p4], [l, s1]], dof: 0}
  - {id: 40, contacts: [['11', B], ['4', P], [e, p4], [l, s1]], dof: 0}
  - {id: 41, contacts: [['5', P], [e, p1]], dof: 1}
  - {id: 42, contacts: [['1', P], ['2', S]], dof: 1}
  - {id: 43, contacts: [['1', P], ['2', S], [a, p1]], dof: 0}
  - {id: 44, contacts: [['1', P], ['2', P], ['2', S], [a, p1], [b, p1], [b, p4]], dof: 0}
  - {id: 45, contacts: [['1', P], ['16', B], ['2', P], ['2', S], [a, p1], [b, p1], [b, p4], [p, s2]], dof: 0}
transitions:
  - [1, 2]
  - [2, 3]
  - [3, 1]
  - [1, 4]
  - [4, 5]
  - [5, 6]
  - [6, 7]
  - [7, 8]
  - [8, 9]
  - [9, 10]
  - [10, 11]
  - [2, 12]
  - [12, 13]
  - [13, 14]
  - [14, 13]
  - [13, 9]
  - [6, 15]
  - [15, 9]
  - [9, 16]
  - [16, 17]
  - [17, 18]
  - [18, 17]
  - [17, 9]
  - [2, 19]
  - [19, 20]
  - [20, 9]
  - [9, 4]
  - [6, 4]
  - [4, 6]
  - [8, 21]
  - [21, 9]
  - [1, 19]
  - [19, 2]
  - [3, 22]
  - [22, 9]
  - [1, 20]
  - [20, 19]
  - [22, 1]
  - [1, 9]
  - [1, 23]
  - [23, 1]
  - [1, 24]
  - [24, 25]
  - [25, 1]
  - [1, 26]
  - [26, 25]
  - [1, 25]
  - [2, 1]
  - [7, 9]
  - [11, 10]
  - [20, 1]
  - [1, 5]
  - [5, 4]
  - [4, 9]
  - [25, 24]
  - [12, 4]
  - [1, 27]
  - [3, 5]
  - [4, 8]
  - [23, 20]
  - [9, 28]
  - [28, 29]
  - [1, 30]
  - [30, 31]
  - [31, 32]
  - [32, 30]
  - [30, 1]
  - [1, 33]
  - [2, 20]
  - [20, 34]
  - [34, 35]
  - [35, 4]
  - [8, 18]
  - [18, 9]
  - [1, 36]
  - [36, 1]
  - [1, 37]
  - [37, 1]
  - [3, 4]
  - [1, 38]
  - [38, 1]
  - [24, 2]
  - [2, 24]
  - [2, 39]
  - [39, 40]
  - [40, 1]
  - [26, 41]
  - [41, 26]
  - [41, 25]
  - [2, 5]
  - [6, 8]
  - [18, 16]
  - [16, 9]
  - [9, 42]
  - [42, 43]
  - [43, 44]
  - [44, 45]
  - [20, 38]
  - [5, 15]
  - [15, 6]
start: 1
goal: 11
demonstrations:
  - {name: tilt-in-seed0, log: demos/tilt-in-seed0.npz}
  - {name: steep-seed0, log: demos/steep-seed0.npz}
  - {name: wasteful-loop-seed0, log: demos/wasteful-loop-seed0.npz}
  - {name: slide-in-seed0, log: demos/slide-in-seed0.npz}
  - {name: shallow-seed0, log: demos/shallow-seed0.npz}
dispositions:
  balanced: {}
  fast: {time: 10.0}
  reliable: {reliability: 10.0}
  short: {length: 10.0}
  familiar: {count: 10.0}
