# Continuous Rock-Sample, as the built-in `--env rock-sample`
# (include/sabpi/benchmarks/rock_sample.hpp): a rover with half a tank of fuel must sample one
# rock, and wants a good one; it judges each rock (accuracy 0.8) from within 2 m of it.
name: rock-sample
description: car with fuel, 3 rocks, G fuel & (!sample U (sample & good))
robot:
  model: fuel_car
  integrator: rk4
  speed_min: -1
  speed_max: 1
  control_lower: [-1, -1]
  control_upper: [1, 1]
  fuel_weight: 10          # prefer nodes that spent less fuel (sampled at a full tank)
workspace: {lower: [0, 0], upper: [10, 10]}
hidden:
  booleans:
    - {name: good0, prior: 0.5}
    - {name: good1, prior: 0.6}
    - {name: good2, prior: 0.7}
regions:
  - name: fuel
    shape: {halfspace: {axis: 4, value: 0, side: above}}   # fuel >= 0
    label: [fuel]
  - name: rock0
    shape: {ball: {axes: [0, 1], center: [3, 7], radius: 0.5}}
    label: {sample: true, good: good0}
  - name: rock1
    shape: {ball: {axes: [0, 1], center: [6, 3], radius: 0.5}}
    label: {sample: true, good: good1}
  - name: rock2
    shape: {ball: {axes: [0, 1], center: [8, 8], radius: 0.5}}
    label: {sample: true, good: good2}
observations:
  - name: rock0_sensor
    shape: {ball: {axes: [0, 1], center: [3, 7], radius: 2}}
    sensor: {type: boolean, variable: good0, accuracy: 0.8}
  - name: rock1_sensor
    shape: {ball: {axes: [0, 1], center: [6, 3], radius: 2}}
    sensor: {type: boolean, variable: good1, accuracy: 0.8}
  - name: rock2_sensor
    shape: {ball: {axes: [0, 1], center: [8, 8], radius: 2}}
    sensor: {type: boolean, variable: good2, accuracy: 0.8}
task: G fuel & (!sample U (sample & good))
start: [1, 1, 0.7853981633974483, 0, 0.5]     # (x, y, heading pi/4, speed, fuel)
sample:
  lower: [0, 0, -3.141592653589793, -1, 0.5]
  upper: [10, 10, 3.141592653589793, 1, 0.5]
acceptance: absorbing
