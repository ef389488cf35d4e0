# The paper's physical test (Table 10): 16 balls thrown by hand into the field, collected in
# groups of 8 (the track holds 8), the robot returning to the clearing point after each group to
# serve them out. Success when the mission time t (serving excluded) stays under
# T_limit = 2 s_p / v0 (eqs. 21–22); SpeedRate = v̄ / v0 (eqs. 25–27); v0 = 0.5 m/s.
name: paper_16_balls
description: 16 balls scattered in the 10 m field, trips of 8, serving at the clearing point
seed: 1
duration: 400 s
plant:
  scatter: {count: 16, keep_out: 1.0}
  storage: {track_capacity: 8}
checks:
  # min_speed_rate: the reference firmware's lowest over seeds 1-10 is 0.670 (seed 8); 0.05 below it
  mission: {v0: 0.5, t_limit: true, min_speed_rate: 0.62}
  serve: {clearing_radius: 1.0, max_duration: 20 s}
  estimator: {mean: 0.45, max: 0.60}  # mean: what the sensors allow (the reference estimator: up to 0.36 m)
