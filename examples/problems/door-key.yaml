# Door-Key, as the built-in `--env door-key` (include/sabpi/benchmarks/door_key.hpp): find the
# correct key among three key regions, then go through the door. Observations are perfect.
name: door-key
description: 2-D single integrator, 3 keys, (!door U correctkey) & F door
robot:
  model: single_integrator
  dimension: 2
  control_lower: [-1, -1]
  control_upper: [1, 1]
  integrator: rk4
workspace: {lower: [0, 0], upper: [10, 10]}
obstacles:
  - box: {axes: [0, 1], lower: [3, 3], upper: [7, 5]}   # the central wall
hidden:
  states:   # which key is the correct one
    - {name: key0, prior: 0.3333333333333333}
    - {name: key1, prior: 0.3333333333333333}
    - {name: key2, prior: 0.3333333333333333}
regions:
  - name: key0
    shape: {box: {axes: [0, 1], lower: [1, 8], upper: [2, 9]}}
    label: {correctkey: key0}
  - name: key1
    shape: {box: {axes: [0, 1], lower: [4.5, 8], upper: [5.5, 9]}}
    label: {correctkey: key1}
  - name: key2
    shape: {box: {axes: [0, 1], lower: [8, 8], upper: [9, 9]}}
    label: {correctkey: key2}
  - name: door
    shape: {box: {axes: [0, 1], lower: [8, 1], upper: [9, 2]}}
    label: [door]
observations:
  - name: key0
    shape: {box: {axes: [0, 1], lower: [1, 8], upper: [2, 9]}}
    sensor: {type: indicator, when: key0, outcome: correctkey}
  - name: key1
    shape: {box: {axes: [0, 1], lower: [4.5, 8], upper: [5.5, 9]}}
    sensor: {type: indicator, when: key1, outcome: correctkey}
  - name: key2
    shape: {box: {axes: [0, 1], lower: [8, 8], upper: [9, 9]}}
    sensor: {type: indicator, when: key2, outcome: correctkey}
task: (!door U correctkey) & F door
start: [1, 1]
sample: {lower: [0, 0], upper: [10, 10]}
acceptance: absorbing
