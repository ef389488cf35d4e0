# Limits: the storage at its capacity on every trip and the serve at its longest. 24 balls lie
# in 8 tight clusters of 3 (5 cm apart): the brush takes them in quick succession, each trip
# fills the track to its capacity (8) and serves it whole, and the map must keep neighbours
# apart. The storage check judges every ball the running brush meets while the storage is full.
# Not reached: the wheel clamp (the reference firmware never asks for more than 153 rpm,
# v0 + |omega|max x half the track), nor a storage overfilled by a firmware that plans past its
# capacity: the map resolves the clustered balls one by one, so a trip of 8 planned balls is 8
# balls (docs/checks.md).
name: limits
description: 24 balls in 8 clusters of 3, each trip filling the track to its capacity
seed: 1
duration: 600 s
plant:
  balls:
    - [2.000, 2.000]
    - [2.050, 2.000]
    - [2.025, 2.045]
    - [-2.000, 3.000]
    - [-1.950, 3.000]
    - [-1.975, 3.045]
    - [3.000, -1.500]
    - [3.050, -1.500]
    - [3.025, -1.455]
    - [-3.000, -2.000]
    - [-2.950, -2.000]
    - [-2.975, -1.955]
    - [0.000, 3.800]
    - [0.050, 3.800]
    - [0.025, 3.845]
    - [0.000, -3.500]
    - [0.050, -3.500]
    - [0.025, -3.455]
    - [3.800, 1.000]
    - [3.850, 1.000]
    - [3.825, 1.045]
    - [-3.800, 0.500]
    - [-3.750, 0.500]
    - [-3.775, 0.545]
checks:
  mission: {v0: 0.5}
  # A cluster maps as one entry or two; an entry whose balls the brush swept with its neighbour's
  # stays in the map until the robot visits it (the reference firmware: BallsRemaining over the
  # floor's count by 2 for up to 23 s on seeds 1-10). The slack is the cluster's spare ball.
  state: {remaining_slack: 2}
  serve: {max_duration: 20 s}
