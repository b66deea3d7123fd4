name: table
robot: {model: double_integrator, dimension: 3, integrator: euler, velocity_weight: 0.25}
workspace: {lower: [0, 0, 0], upper: [4, 4, 2]}
hidden:
  states:
    - {name: left, prior: 0.2}
    - {name: middle, prior: 0.3}
    - {name: right, prior: 0.5}
regions:
  - name: goal
    shape: {any: [{box: {axes: [0, 1], lower: [3, 3], upper: [4, 4]}}, {halfspace: {axis: 2, value: 1.5}}]}
    label: {goal: {not: middle}, bad: {any: [middle, {all: [left, right]}]}}
observations:
  - name: look
    shape: {half_ball: {axes: [0, 1, 2], center: [2, 2, 0], radius: 1, cut: 2, side: upper}}
    sensor: {type: table, outcomes: [l, m, r], likelihood: [[0.8, 0.1, 0.1], [0.1, 0.8, 0.1], [0.1, 0.1, 0.8]]}
task: "!bad U goal"
start: [1, 1, 0.5, 0, 0, 0]
sample: {lower: [0, 0, 0, -1, -1, -1], upper: [4, 4, 2, 1, 1, 1]}
solver: {k: 100, c: 0.1, t_prop: 0.5, dt: 0.05, nn_approximation: 0, seed: 7}
acceptance: absorbing
