# Three balls near the clearing point, a few tens of seconds: the fast end-to-end check.
name: smoke
description: three balls within 2.5 m of the clearing point, collected and served in one trip
seed: 1
duration: 90 s
plant:
  balls: [[1.2, 1.5], [-1.0, 2.0], [0.6, -1.8]]
checks:
  estimator: {mean: 0.45, max: 0.60}  # mean: what the sensors allow (the reference estimator: up to 0.36 m)
