# Written by: hds discover spindle --budget-s 300 --seed 0 --include demos/tilt-in-seed0.npz --include demos/steep-seed2.npz --include demos/wasteful-loop-seed0.npz --include demos/slide-in-seed0.npz --include demos/shallow-seed0.npz
# 63 refined states of 41 formations, 134 transitions in 305 s simulated (14.1 s wall), in contact 55 % of the time
# coverage (simulated s: formations): 51: 36, 102: 41, 153: 45, 204: 54, 254: 60, 305: 63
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
  contact_tolerance_m: 0.0002
  variation:
    friction: [0.3, 0.7]
    placement_error_m: 0.001
    actuation_noise: 0.02
refine:
  - {channel: compression, bands_m: [0.015]}
  - {channel: theta, bands_deg: [18.0], states: contact}
states:
  - {id: 1·c0, label: free·c0, contacts: [], dof: 3, bands: [c0]}
  - {id: 2·c0·t1, contacts: [['4', S]], dof: 2, bands: [c0, t1]}
  - {id: 3·c0·t1, contacts: [['4', S], [d, p4]], dof: 1, bands: [c0, t1]}
  - {id: 4·c0·t1, contacts: [['2', S], [d, p3]], dof: 1, bands: [c0, t1]}
  - {id: 4·c1·t1, contacts: [['2', S], [d, p3]], dof: 1, bands: [c1, t1]}
  - {id: 5·c1·t1, contacts: [['4', D], [d, p3]], dof: 1, bands: [c1, t1]}
  - {id: 6·c1·t1, contacts: [['2', S], ['4', D], [d, p3]], dof: 0, bands: [c1, t1]}
  - {id: 7·c1·t0, contacts: [['2', S], ['4', D], [d, p3], [d, s4]], dof: 0, bands: [c1, t0]}
  - {id: 8·c1·t0, contacts: [['2', S], ['4', D], [d, s4]], dof: 0, bands: [c1, t0]}
  - {id: 9·c1·t0, contacts: [['2', S]], dof: 2, bands: [c1, t0]}
  - {id: 10·c1·t0, contacts: [['2', P], ['2', S]], dof: 1, bands: [c1, t0]}
  - {id: 10·c0·t0, contacts: [['2', P], ['2', S]], dof: 1, bands: [c0, t0]}
  - {id: 11, label: goal, contacts: [['14', B], ['14', C], ['2', P], ['2', S]], dof: 1}
  - {id: 12·c0·t1, contacts: [[d, p3]], dof: 2, bands: [c0, t1]}
  - {id: 12·c1·t1, contacts: [[d, p3]], dof: 2, bands: [c1, t1]}
  - {id: 9·c1·t1, contacts: [['2', S]], dof: 2, bands: [c1, t1]}
  - {id: 13·c1·t1, contacts: [['2', S], [d, s3]], dof: 1, bands: [c1, t1]}
  - {id: 14·c1·t1, contacts: [['2', S], ['3', D], [d, s3]], dof: 0, bands: [c1, t1]}
  - {id: 14·c1·t0, contacts: [['2', S], ['3', D], [d, s3]], dof: 0, bands: [c1, t0]}
  - {id: 15·c0·t1, contacts: [['4', S], [l, s1]], dof: 1, bands: [c0, t1]}
  - {id: 16·c0·t1, contacts: [['4', S], [d, p4], [l, s1]], dof: 0, bands: [c0, t1]}
  - {id: 17·c0·t1, contacts: [[l, s1]], dof: 2, bands: [c0, t1]}
  - {id: 9·c0·t1, contacts: [['2', S]], dof: 2, bands: [c0, t1]}
  - {id: 6·c1·t0, contacts: [['2', S], ['4', D], [d, p3]], dof: 0, bands: [c1, t0]}
  - {id: 4·c1·t0, contacts: [['2', S], [d, p3]], dof: 1, bands: [c1, t0]}
  - {id: 15·c0·t0, contacts: [['4', S], [l, s1]], dof: 1, bands: [c0, t0]}
  - {id: 15·c1·t0, contacts: [['4', S], [l, s1]], dof: 1, bands: [c1, t0]}
  - {id: 2·c1·t0, contacts: [['4', S]], dof: 2, bands: [c1, t0]}
  - {id: 3·c1·t0, contacts: [['4', S], [d, p4]], dof: 1, bands: [c1, t0]}
  - {id: 17·c0·t0, contacts: [[l, s1]], dof: 2, bands: [c0, t0]}
  - {id: 18·c0·t0, contacts: [[k, s1]], dof: 2, bands: [c0, t0]}
  - {id: 19·c0·t1, contacts: [[e, p4]], dof: 2, bands: [c0, t1]}
  - {id: 20·c0·t1, contacts: [['5', P]], dof: 2, bands: [c0, t1]}
  - {id: 21·c0·t0, contacts: [[e, p1]], dof: 2, bands: [c0, t0]}
  - {id: 20·c0·t0, contacts: [['5', P]], dof: 2, bands: [c0, t0]}
  - {id: 12·c1·t0, contacts: [[d, p3]], dof: 2, bands: [c1, t0]}
  - {id: 22·c0·t0, contacts: [[e, s1]], dof: 2, bands: [c0, t0]}
  - {id: 23·c0·t0, contacts: [['5', A], [e, s1]], dof: 1, bands: [c0, t0]}
  - {id: 24·c0·t0, contacts: [['5', A]], dof: 2, bands: [c0, t0]}
  - {id: 25·c1·t0, contacts: [['12', B], ['4', S], [d, p4]], dof: 0, bands: [c1, t0]}
  - {id: 26·c1·t0, contacts: [['12', B], ['3', S], ['4', S], [d, p3], [d, p4]], dof: 0, bands: [c1, t0]}
  - {id: 2·c1·t1, contacts: [['4', S]], dof: 2, bands: [c1, t1]}
  - {id: 27·c1·t0, contacts: [['4', S], [d, p4], [m, s2]], dof: 0, bands: [c1, t0]}
  - {id: 28·c0·t1, contacts: [[a, p4]], dof: 2, bands: [c0, t1]}
  - {id: 29·c0·t1, contacts: [['8', S]], dof: 2, bands: [c0, t1]}
  - {id: 30·c0·t1, contacts: [['3', S], ['4', S], [d, p3], [d, p4], [l, s1]], dof: 0, bands: [c0, t1]}
  - {id: 31·c0·t1, contacts: [[d, p3], [l, s1]], dof: 1, bands: [c0, t1]}
  - {id: 5·c1·t0, contacts: [['4', D], [d, p3]], dof: 1, bands: [c1, t0]}
  - {id: 32·c1·t0, contacts: [['4', D], [d, p3], [d, s4]], dof: 0, bands: [c1, t0]}
  - {id: 33·c1·t0, contacts: [['2', S], ['3', D], ['4', D], [d, s3], [d, s4]], dof: 0, bands: [c1, t0]}
  - {id: 34·c0·t0, contacts: [['11', B]], dof: 2, bands: [c0, t0]}
  - {id: 2·c0·t0, contacts: [['4', S]], dof: 2, bands: [c0, t0]}
  - {id: 35·c0·t1, contacts: [['1', P]], dof: 2, bands: [c0, t1]}
  - {id: 36·c0·t1, contacts: [['2', S], [d, p3], [l, s1]], dof: 0, bands: [c0, t1]}
  - {id: 19·c1·t1, contacts: [[e, p4]], dof: 2, bands: [c1, t1]}
  - {id: 19·c1·t0, contacts: [[e, p4]], dof: 2, bands: [c1, t0]}
  - {id: 19·c0·t0, contacts: [[e, p4]], dof: 2, bands: [c0, t0]}
  - {id: 37·c0·t0, contacts: [['4', A], [e, p1]], dof: 1, bands: [c0, t0]}
  - {id: 38·c0·t1, contacts: [['1', P], ['2', S], ['8', P], [a, p1], [a, p4]], dof: 0, bands: [c0, t1]}
  - {id: 39·c0·t1, contacts: [['1', P], ['2', S]], dof: 1, bands: [c0, t1]}
  - {id: 20·c1·t0, contacts: [['5', P]], dof: 2, bands: [c1, t0]}
  - {id: 40·c0·t0, contacts: [['11', B], [l, s1]], dof: 1, bands: [c0, t0]}
  - {id: 41·c1·t0, contacts: [['2', S], [d, p3], [d, s4]], dof: 0, bands: [c1, t0]}
transitions:
  - [1·c0, 2·c0·t1]
  - [2·c0·t1, 3·c0·t1]
  - [3·c0·t1, 1·c0]
  - [1·c0, 4·c0·t1]
  - [4·c0·t1, 4·c1·t1]
  - [4·c1·t1, 5·c1·t1]
  - [5·c1·t1, 6·c1·t1]
  - [6·c1·t1, 7·c1·t0]
  - [7·c1·t0, 8·c1·t0]
  - [8·c1·t0, 9·c1·t0]
  - [9·c1·t0, 10·c1·t0]
  - [10·c1·t0, 10·c0·t0]
  - [10·c0·t0, 11]
  - [2·c0·t1, 1·c0]
  - [4·c0·t1, 12·c0·t1]
  - [12·c0·t1, 12·c1·t1]
  - [12·c1·t1, 5·c1·t1]
  - [7·c1·t0, 9·c1·t0]
  - [4·c1·t1, 12·c1·t1]
  - [5·c1·t1, 9·c1·t1]
  - [9·c1·t1, 13·c1·t1]
  - [13·c1·t1, 14·c1·t1]
  - [14·c1·t1, 14·c1·t0]
  - [14·c1·t0, 9·c1·t0]
  - [2·c0·t1, 15·c0·t1]
  - [15·c0·t1, 16·c0·t1]
  - [16·c0·t1, 17·c0·t1]
  - [17·c0·t1, 9·c0·t1]
  - [9·c0·t1, 4·c0·t1]
  - [4·c1·t1, 6·c1·t1]
  - [6·c1·t1, 6·c1·t0]
  - [6·c1·t0, 4·c1·t0]
  - [4·c1·t0, 7·c1·t0]
  - [1·c0, 15·c0·t0]
  - [15·c0·t0, 15·c1·t0]
  - [15·c1·t0, 2·c1·t0]
  - [2·c1·t0, 3·c1·t0]
  - [3·c1·t0, 9·c1·t0]
  - [1·c0, 17·c0·t0]
  - [17·c0·t0, 15·c0·t0]
  - [1·c0, 18·c0·t0]
  - [18·c0·t0, 1·c0]
  - [1·c0, 19·c0·t1]
  - [19·c0·t1, 20·c0·t1]
  - [20·c0·t1, 1·c0]
  - [1·c0, 21·c0·t0]
  - [21·c0·t0, 20·c0·t0]
  - [20·c0·t0, 1·c0]
  - [1·c0, 20·c0·t0]
  - [1·c0, 17·c0·t1]
  - [17·c0·t1, 1·c0]
  - [17·c0·t0, 1·c0]
  - [17·c0·t1, 17·c0·t0]
  - [1·c0, 12·c0·t1]
  - [12·c1·t1, 12·c1·t0]
  - [12·c1·t0, 4·c1·t0]
  - [4·c1·t0, 9·c1·t0]
  - [20·c0·t0, 20·c0·t1]
  - [20·c0·t1, 19·c0·t1]
  - [1·c0, 20·c0·t1]
  - [8·c1·t0, 14·c1·t0]
  - [1·c0, 22·c0·t0]
  - [22·c0·t0, 23·c0·t0]
  - [23·c0·t0, 24·c0·t0]
  - [24·c0·t0, 22·c0·t0]
  - [22·c0·t0, 24·c0·t0]
  - [24·c0·t0, 1·c0]
  - [3·c1·t0, 25·c1·t0]
  - [25·c1·t0, 26·c1·t0]
  - [26·c1·t0, 4·c1·t0]
  - [1·c0, 9·c0·t1]
  - [13·c1·t1, 14·c1·t0]
  - [3·c0·t1, 2·c0·t1]
  - [2·c0·t1, 2·c1·t1]
  - [2·c1·t1, 2·c1·t0]
  - [2·c1·t0, 25·c1·t0]
  - [25·c1·t0, 27·c1·t0]
  - [27·c1·t0, 9·c1·t0]
  - [1·c0, 28·c0·t1]
  - [28·c0·t1, 4·c0·t1]
  - [4·c0·t1, 28·c0·t1]
  - [28·c0·t1, 29·c0·t1]
  - [29·c0·t1, 1·c0]
  - [19·c0·t1, 2·c0·t1]
  - [2·c1·t0, 2·c1·t1]
  - [2·c0·t1, 30·c0·t1]
  - [30·c0·t1, 31·c0·t1]
  - [31·c0·t1, 12·c0·t1]
  - [5·c1·t1, 5·c1·t0]
  - [5·c1·t0, 32·c1·t0]
  - [32·c1·t0, 7·c1·t0]
  - [8·c1·t0, 33·c1·t0]
  - [33·c1·t0, 9·c1·t0]
  - [1·c0, 34·c0·t0]
  - [34·c0·t0, 1·c0]
  - [2·c0·t1, 2·c0·t0]
  - [2·c0·t0, 1·c0]
  - [17·c0·t1, 31·c0·t1]
  - [31·c0·t1, 35·c0·t1]
  - [35·c0·t1, 9·c0·t1]
  - [9·c0·t1, 36·c0·t1]
  - [3·c1·t0, 26·c1·t0]
  - [26·c1·t0, 9·c1·t0]
  - [2·c0·t1, 19·c0·t1]
  - [2·c1·t1, 19·c1·t1]
  - [19·c1·t1, 19·c1·t0]
  - [19·c1·t0, 20·c0·t0]
  - [3·c1·t0, 4·c1·t0]
  - [7·c1·t0, 14·c1·t0]
  - [2·c1·t1, 2·c0·t1]
  - [1·c0, 29·c0·t1]
  - [1·c0, 19·c0·t0]
  - [19·c0·t0, 20·c0·t0]
  - [21·c0·t0, 1·c0]
  - [21·c0·t0, 37·c0·t0]
  - [37·c0·t0, 1·c0]
  - [33·c1·t0, 14·c1·t0]
  - [28·c0·t1, 38·c0·t1]
  - [38·c0·t1, 39·c0·t1]
  - [39·c0·t1, 28·c0·t1]
  - [9·c0·t1, 39·c0·t1]
  - [39·c0·t1, 9·c0·t1]
  - [4·c0·t1, 9·c0·t1]
  - [39·c0·t1, 9·c1·t1]
  - [19·c0·t1, 19·c1·t1]
  - [19·c1·t1, 2·c1·t1]
  - [19·c1·t1, 20·c1·t0]
  - [20·c1·t0, 20·c0·t0]
  - [17·c0·t0, 34·c0·t0]
  - [34·c0·t0, 40·c0·t0]
  - [40·c0·t0, 34·c0·t0]
  - [4·c0·t1, 12·c1·t1]
  - [7·c1·t0, 41·c1·t0]
  - [41·c1·t0, 7·c1·t0]
start: 1·c0
goal: 11
demonstrations:
  - {name: tilt-in-seed0, log: demos/tilt-in-seed0.npz}
  - {name: steep-seed2, log: demos/steep-seed2.npz}
  - {name: wasteful-loop-seed0, log: demos/wasteful-loop-seed0.npz}
  - {name: slide-in-seed0, log: demos/slide-in-seed0.npz}
  - {name: shallow-seed0, log: demos/shallow-seed0.npz}
dispositions:
  balanced: {}
  fast: {time: 10.0}
  reliable: {reliability: 10.0}
  short: {length: 10.0}
  familiar: {count: 10.0}
