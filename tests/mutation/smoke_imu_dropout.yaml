# The mutation suite's own scenario: smoke.yaml with the IMU out for 20 s while the robot scans
# and drives, so the heading runs on the encoders' yaw rate (the fallback no shipped scenario uses).
extends: ../../bench/scenarios/smoke.yaml
name: smoke_imu_dropout
description: three balls near the clearing point, the IMU silent from 5 s to 25 s
faults:
  - {target: imu, mode: dropout, at: 5 s, for: 20 s}
