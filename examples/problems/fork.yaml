# Fork, as the built-in `--env fork` (include/sabpi/benchmarks/fork.hpp): a second-order car
# reaches the exit through one of two passages, each blocked with probability 0.5; it can look
# at each passage, imperfectly (accuracy 0.8), from a disc in front of it. Optimum 0.65.
name: fork
description: 2nd-order car, two passages possibly blocked, !obs U exit
robot:
  model: second_order_car
  integrator: rk4
  speed_min: -1
  speed_max: 1
  control_lower: [-1, -1]   # (a, omega)
  control_upper: [1, 1]
workspace: {lower: [0, 0], upper: [10, 10]}
obstacles:   # the walls on y in [3, 7], leaving the passages x in (2, 3.5) and (6.5, 8)
  - box: {axes: [0, 1], lower: [0, 3], upper: [2, 7]}
  - box: {axes: [0, 1], lower: [3.5, 3], upper: [6.5, 7]}
  - box: {axes: [0, 1], lower: [8, 3], upper: [10, 7]}
hidden:
  booleans:
    - {name: left_blocked, prior: 0.5}
    - {name: right_blocked, prior: 0.5}
regions:
  - name: left_passage
    shape: {box: {axes: [0, 1], lower: [2, 3], upper: [3.5, 7]}}
    label: {obs: left_blocked}
  - name: right_passage
    shape: {box: {axes: [0, 1], lower: [6.5, 3], upper: [8, 7]}}
    label: {obs: right_blocked}
  - name: exit
    shape: {box: {axes: [0, 1], lower: [0, 8.5], upper: [10, 10]}}
    label: [exit]
observations:
  - name: left_sensor
    shape: {ball: {axes: [0, 1], center: [2.75, 1.75], radius: 1}}
    sensor: {type: boolean, variable: left_blocked, accuracy: 0.8}
  - name: right_sensor
    shape: {ball: {axes: [0, 1], center: [7.25, 1.75], radius: 1}}
    sensor: {type: boolean, variable: right_blocked, accuracy: 0.8}
task: "!obs U exit"
start: [5, 1, 1.5707963267948966, 0]          # (x, y, heading pi/2, speed)
sample:
  lower: [0, 0, -3.141592653589793, -1]
  upper: [10, 10, 3.141592653589793, 1]
acceptance: absorbing
