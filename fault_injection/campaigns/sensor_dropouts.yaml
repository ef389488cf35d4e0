# Dropouts of each sensor stream (camera, GNSS, encoders, IMU, both track lasers), starting
# during collection (30 s and 60 s into the run) or when a serve starts, lasting 0.2 s to 10 s,
# over three seeds of the paper's 16-ball scenario; plus each seed's fault-free golden run.
# 6 streams x 3 starts x 4 lengths = 72 fault sets, 216 faulty runs + 3 golden.
name: sensor_dropouts
scenarios: [../../bench/scenarios/paper_16_balls.yaml]
seeds: [1, 2, 3]
tolerance: 0.10
fault_matrix:
  targets: [camera, gnss, encoders, imu, start_laser, end_laser]
  modes: [dropout]
  at: [30 s, 60 s, serve_start]
  for: [200 ms, 1 s, 3 s, 10 s]
