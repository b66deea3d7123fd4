name: bad
robot: {model: single_integrator, dimension: 2}
workspace: {lower: [0, 0], upper: [1, 1]}
hidden: {booleans: [{name: a, prior: 1.3}]}
task: F a
start: [0.5, 0.5]
sample: {lower: [0, 0], upper: [1, 1]}
