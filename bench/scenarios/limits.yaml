# Limits: the storage at its capacity on every trip and the serve at its longest. 24 balls lie
# in 6 tight clusters of 4 (touching, 42 mm apart centre to centre). The map holds a cluster as
# two or three entries (16-18 for the 24 balls on seeds 1-10), so a trip planned over 8 entries
# meets more balls than the track's 8, and only the full-track laser or a count of the balls
# going in ends it in time. The storage check judges every ball the running brush meets while
# the storage is full, and every ball aboard beyond the track's room.
# Not reached: the wheel clamp (the reference firmware never asks for more than 153 rpm,
# v0 + |omega|max x half the track).
name: limits
description: 24 balls in 6 touching clusters of 4, each trip ended by the full-track laser
seed: 1
duration: 600 s
plant:
  balls:
    - [2.000, 2.000]
    - [2.042, 2.000]
    - [2.000, 2.042]
    - [2.042, 2.042]
    - [-2.000, 3.000]
    - [-1.958, 3.000]
    - [-2.000, 3.042]
    - [-1.958, 3.042]
    - [3.000, -1.500]
    - [3.042, -1.500]
    - [3.000, -1.458]
    - [3.042, -1.458]
    - [-3.000, -2.000]
    - [-2.958, -2.000]
    - [-3.000, -1.958]
    - [-2.958, -1.958]
    - [0.000, 3.800]
    - [0.042, 3.800]
    - [0.000, 3.842]
    - [0.042, 3.842]
    - [0.000, -3.500]
    - [0.042, -3.500]
    - [0.000, -3.458]
    - [0.042, -3.458]
checks:
  mission: {v0: 0.5}
  # A cluster maps as two or three entries; an entry whose balls the brush swept with its
  # neighbour's stays in the map until the robot visits it (the reference firmware: BallsRemaining
  # over the floor's count by 2 for 18.9 s on seed 10 of 1-10). The slack is that entry.
  state: {remaining_slack: 2}
  serve: {max_duration: 20 s}
