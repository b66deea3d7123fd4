# Fire Detection, as the built-in `--env fire-detection`
# (include/sabpi/benchmarks/fire_detection.hpp, docs/fire_detection.md): a quadcopter checks
# three fire sites with noisy sensors and reports at exit A if some site burns, else at exit B.
name: fire-detection
description: 12-state quadcopter, 3 fire sites, G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))
robot:
  model: quadcopter   # Luukkonen's parameters (the defaults)
  integrator: rk4
workspace: {lower: [0, 0, 0], upper: [10, 8, 4]}
obstacles:   # two trees: vertical cylinders of radius 0.35 m, 3 m tall
  - all:
      - ball: {axes: [0, 1], center: [3.75, 3.5], radius: 0.35}
      - halfspace: {axis: 2, value: 3, side: below}
  - all:
      - ball: {axes: [0, 1], center: [6.25, 3.5], radius: 0.35}
      - halfspace: {axis: 2, value: 3, side: below}
hidden:
  booleans:
    - {name: fire0, prior: 0.35}
    - {name: fire1, prior: 0.84}
    - {name: fire2, prior: 0.89}
regions:
  - name: exit_a
    shape: {box: {axes: [0, 1, 2], lower: [0, 0.5, 0], upper: [1, 7.5, 4]}}
    label: {a: true, fire: {any: [fire0, fire1, fire2]}}
  - name: exit_b
    shape: {box: {axes: [0, 1, 2], lower: [9, 0.5, 0], upper: [10, 7.5, 4]}}
    label: {b: true, fire: {any: [fire0, fire1, fire2]}}
propositions: [obs]   # the trees are hard obstacles, so `obs` holds nowhere
observations:         # per site: a dome 2.5 m above it (accuracy 0.7), one on the ground (0.9)
  - name: above0
    shape: {half_ball: {axes: [0, 1, 2], center: [2.5, 5, 2.5], radius: 0.8, cut: 2}}
    sensor: {type: boolean, variable: fire0, accuracy: 0.7}
  - name: close0
    shape: {half_ball: {axes: [0, 1, 2], center: [2.5, 5, 0], radius: 0.8, cut: 2}}
    sensor: {type: boolean, variable: fire0, accuracy: 0.9}
  - name: above1
    shape: {half_ball: {axes: [0, 1, 2], center: [5, 5, 2.5], radius: 0.8, cut: 2}}
    sensor: {type: boolean, variable: fire1, accuracy: 0.7}
  - name: close1
    shape: {half_ball: {axes: [0, 1, 2], center: [5, 5, 0], radius: 0.8, cut: 2}}
    sensor: {type: boolean, variable: fire1, accuracy: 0.9}
  - name: above2
    shape: {half_ball: {axes: [0, 1, 2], center: [7.5, 5, 2.5], radius: 0.8, cut: 2}}
    sensor: {type: boolean, variable: fire2, accuracy: 0.7}
  - name: close2
    shape: {half_ball: {axes: [0, 1, 2], center: [7.5, 5, 0], radius: 0.8, cut: 2}}
    sensor: {type: boolean, variable: fire2, accuracy: 0.9}
task: G !obs & ((!a & !b) U ((a & fire) | (b & !fire)))
# hovering at (5, 1, 1.5): position, velocity, attitude (roll, pitch, yaw), body rates
start: [5, 1, 1.5, 0, 0, 0, 0, 0, 0, 0, 0, 0]
sample:
  lower: [0, 0, 0, -1, -1, -1, -0.2, -0.2, -3.141592653589793, -0.5, -0.5, -0.5]
  upper: [10, 8, 4, 1, 1, 1, 0.2, 0.2, 3.141592653589793, 0.5, 0.5, 0.5]
acceptance: absorbing
