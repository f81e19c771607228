# The peg-in-hole task as a hybrid dynamic system, for the force DEC (paper 2 + issue 5).
# States from the wrist force and the peg tip's height above the plate (ψ in force.py):
# free; the tip pressing on the plate surface; the tip below the surface (in the hole);
# inserted to the success depth. Command frame: the tool's linear velocity x, y, z (world).
hds: 1
name: peg-in-hole
description: UR5 peg-in-hole after the DMP approach, with a force strategy per transition.
states:
  - {id: free, contacts: [], dof: 3}
  - {id: on-surface, label: tip pressing on the plate, contacts: [[tip, top]], dof: 2}
  - {id: in-hole, label: tip below the surface, contacts: [[tip, bore]], dof: 1}
  - {id: inserted, label: peg inserted to depth, contacts: [[peg, bore]], dof: 1}
transitions:
  - [free, on-surface]
  - [free, in-hole]
  - [on-surface, in-hole]
  - [on-surface, free]
  - [in-hole, inserted]
start: free
goal: inserted
controllers:
  - transition: [free, on-surface]
    strategy: guarded-move
    direction: [0, 0, -1]
    speed_m_s: 0.005
    contact_force_n: 8
    anchor: goal
    timeout_s: 10
  - transition: [on-surface, in-hole]
    strategy: spiral-search
    axis: [0, 0, -1]
    force_n: 8
    pitch_m: 0.0008
    speed_m_s: 0.004
    max_radius_m: 0.006
    anchor: goal
    timeout_s: 20
  - transition: [in-hole, inserted]
    strategy: compliant-insertion
    axis: [0, 0, -1]
    force_n: 10
    speed_m_s: 0.005
    compliant: [[1, 0, 0], [0, 1, 0]]
    timeout_s: 10
