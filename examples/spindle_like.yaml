# A spindle-like insertion task: the automaton fragment and five demonstrations of
# Chen & McCarragher, 'Programming by Demonstration - Constructing Task Level Plans in a Hybrid
# Dynamic Framework' (paper 1). State ids follow the paper (2 free, 1 both ends seated); the
# demonstrations contain the fragments its text quotes (2-21-27-33, 27-8-38-8-54, 8-38-8-16-64),
# and the dispositions select the paths of its Figure 6, none of which was demonstrated:
#   balanced, fast        -> 2-5-6-7-8-54-47-1
#   short, familiar       -> 2-21-27-8-54-47-1
#   reliable              -> 2-21-29-28-9-65-60-55-54-47-1
# The contact formations are illustrative (support vertices lettered, edges numbered); the
# simulated spindle task discovers its own full automaton.
hds: 1
name: spindle-like
description: Axially compressible spindle inserted between two supports (paper 1, section 2).
states:
  - {id: 2, label: free, contacts: [], dof: 3}
  - {id: 3, label: plunger end on left support top, contacts: [[a, 1]], dof: 2}
  - {id: 4, label: rigid end on right support top, contacts: [[e, 4]], dof: 2}
  - {id: 10, label: rigid end against right support front, contacts: [[f, 3]], dof: 2}
  - {id: 5, label: plunger corner on left front edge, contacts: [[a, 7]], dof: 2}
  - {id: 11, label: plunger edge on left corner, contacts: [[b, 2]], dof: 2}
  - {id: 12, label: plunger corner on left recess lip, contacts: [[c, 7]], dof: 2}
  - {id: 13, label: plunger side along left front, contacts: [[a, 7], [b, 2]], dof: 1}
  - {id: 6, label: plunger in left recess mouth, contacts: [[a, 7], [c, 2]], dof: 1}
  - {id: 7, label: plunger seated and spindle tilted, contacts: [[c, 2], [d, 5]], dof: 1}
  - {id: 8, label: plunger seated and rigid end free, contacts: [[d, 5]], dof: 2}
  - {id: 9, label: plunger seated and body on left lip, contacts: [[d, 5], [a, 6]], dof: 1}
  - {id: 16, label: rigid end on right front edge, contacts: [[d, 5], [e, 8]], dof: 2}
  - {id: 17, label: rigid end on right top, contacts: [[d, 5], [e, 4]], dof: 2}
  - {id: 21, label: spindle side on left support corner, contacts: [[b, 6]], dof: 2}
  - {id: 27, label: plunger end in left recess and compressing, contacts: [[b, 6], [c, 5]], dof: 2}
  - {id: 22, label: plunger end on recess floor, contacts: [[c, 1]], dof: 2}
  - {id: 23, label: plunger corner on recess back, contacts: [[c, 3]], dof: 2}
  - {id: 28, label: plunger tip and side on left support, contacts: [[a, 6], [c, 5]], dof: 1}
  - {id: 29, label: spindle side along left support, contacts: [[a, 6], [b, 6]], dof: 1}
  - {id: 33, label: compressed and rigid end at right recess, contacts: [[d, 5], [f, 8]], dof: 1}
  - {id: 34, label: compressed and rigid corner on right recess, contacts: [[d, 5], [g, 8]], dof: 1}
  - {id: 38, label: rigid end on right recess lip, contacts: [[d, 5], [g, 4]], dof: 1}
  - {id: 39, label: rigid end on right recess lip and tilted, contacts: [[d, 5], [g, 3]], dof: 1}
  - {id: 47, label: rigid end in right recess mouth, contacts: [[d, 5], [h, 8], [g, 2]], dof: 1}
  - {id: 54, label: rigid end at right recess edge, contacts: [[d, 5], [h, 8]], dof: 1}
  - {id: 55, label: rigid end sliding into right recess, contacts: [[d, 5], [h, 4]], dof: 1}
  - {id: 60, label: rigid end against right recess wall, contacts: [[d, 5], [a, 6], [h, 4]], dof: 0}
  - {id: 64, label: rigid end dropping into right recess, contacts: [[d, 5], [f, 2]], dof: 1}
  - {id: 65, label: both ends on supports and rigid end high, contacts: [[d, 5], [a, 6], [e, 8]], dof: 1}
  - {id: 1, label: both ends seated, contacts: [[d, 5], [h, 2]], dof: 0}
transitions:
  # from 2
  - [2, 5]
  - [2, 21]
  - [2, 3]
  - [2, 4]
  - [2, 10]
  # from 3
  - [3, 2]
  - [3, 5]
  - [3, 11]
  # from 4
  - [4, 2]
  - [4, 10]
  # from 10
  - [10, 2]
  - [10, 4]
  - [10, 12]
  # from 5
  - [5, 6]
  - [5, 9]
  - [5, 2]
  - [5, 11]
  - [5, 12]
  # from 11
  - [11, 5]
  - [11, 3]
  - [11, 13]
  # from 12
  - [12, 5]
  - [12, 13]
  # from 13
  - [13, 11]
  - [13, 6]
  # from 6
  - [6, 7]
  - [6, 9]
  - [6, 5]
  - [6, 13]
  # from 7
  - [7, 8]
  - [7, 6]
  # from 8
  - [8, 38]
  - [8, 54]
  - [8, 16]
  - [8, 9]
  - [8, 7]
  - [8, 33]
  # from 9
  - [9, 65]
  - [9, 8]
  - [9, 28]
  # from 16
  - [16, 64]
  - [16, 8]
  - [16, 17]
  # from 17
  - [17, 16]
  - [17, 8]
  # from 21
  - [21, 27]
  - [21, 29]
  # from 27
  - [27, 33]
  - [27, 8]
  - [27, 21]
  - [27, 22]
  - [27, 23]
  # from 22
  - [22, 27]
  - [22, 2]
  # from 23
  - [23, 27]
  - [23, 2]
  # from 28
  - [28, 9]
  - [28, 29]
  # from 29
  - [29, 28]
  - [29, 21]
  # from 33
  - [33, 8]
  - [33, 34]
  # from 34
  - [34, 33]
  - [34, 1]
  # from 38
  - [38, 8]
  - [38, 39]
  # from 39
  - [39, 38]
  - [39, 8]
  # from 47
  - [47, 1]
  - [47, 54]
  # from 54
  - [54, 47]
  - [54, 55]
  - [54, 8]
  # from 55
  - [55, 54]
  - [55, 60]
  # from 60
  - [60, 55]
  - [60, 65]
  # from 64
  - [64, 1]
  - [64, 16]
  # from 65
  - [65, 60]
  - [65, 9]
start: 2
goal: 1
demonstrations:
  - name: path-1
    path: [2, 21, 27, 33, 8, 38, 8, 16, 64, 1]
    durations: [2.6, 5.8, 6.4, 3.1, 3.2, 3.6, 4.2, 5.1, 4.4]
  - name: path-2
    path: [2, 21, 27, 8, 38, 8, 54, 47, 1]
    durations: [2.2, 6.3, 5.2, 2.9, 3.8, 2.6, 1.3, 1.1]
  - name: path-3
    path: [2, 5, 6, 7, 8, 16, 64, 1]
    durations: [1.1, 0.8, 0.9, 1.2, 3.9, 4.8, 4.1]
  - name: path-4
    path: [2, 21, 29, 28, 9, 8, 54, 47, 1]
    durations: [2.4, 3.1, 2.6, 2.4, 3.2, 2.5, 1.2, 0.9]
  - name: path-5
    path: [2, 5, 6, 9, 65, 60, 55, 54, 47, 1]
    durations: [1.0, 0.9, 2.1, 2.6, 2.1, 1.9, 2.2, 1.1, 1.0]
dispositions:
  balanced: {}            # every weight 1
  fast: {time: 10}
  reliable: {reliability: 10}
  short: {length: 10}
  familiar: {count: 10}    # what the demonstrator did most often
