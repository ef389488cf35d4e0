# The 15 true ball positions of the paper's Table 8 (its global-positioning experiment), here
# collected and served; the estimator check compares the robot's own pose with the truth.
name: paper_table8_15_balls
description: the 15 ball positions of Table 8, collected in trips of 8
seed: 1
duration: 400 s
plant:
  balls:
    - [-4.36, -2.78]
    - [4.43, -0.74]
    - [-2.53, -0.25]
    - [-3.23, 3.32]
    - [3.30, -3.80]
    - [-2.26, 0.41]
    - [3.88, 4.38]
    - [1.83, 4.26]
    - [-1.24, -2.26]
    - [2.25, 0.86]
    - [-1.65, 2.61]
    - [0.68, -3.18]
    - [-4.44, -4.65]
    - [2.98, 1.69]
    - [0.33, 2.23]
checks:
  mission: {v0: 0.5}
  estimator: {mean: 0.45, max: 0.60}  # mean: what the sensors allow (the reference estimator: up to 0.36 m)
