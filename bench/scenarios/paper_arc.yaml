# The paper's Table 9 set-up: from the clearing point, facing +y, the robot turns onto an arc
# towards (4.20, 4.14); here a single ball there makes the reference firmware drive it (the NN
# PID turns at a bounded rate, so the path is a curve). The check that matters is the
# estimator's: the paper's Kalman estimate erred by 5.79 cm on average, 9.98 cm at most.
name: paper_arc
description: one ball at (4.20, 4.14); the pose estimate against the truth along the way
seed: 1
duration: 120 s
plant:
  balls: [[4.20, 4.14]]
checks:
  mission: {t_limit: false}   # one ball: start-up and the scan dominate t; this run is about the estimate
  estimator: {mean: 0.45, max: 0.60}  # mean: what the sensors allow (the reference estimator: up to 0.36 m)
