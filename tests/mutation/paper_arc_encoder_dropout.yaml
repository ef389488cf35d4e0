# The mutation suite's own scenario: paper_arc.yaml with the wheel encoders out for 10 s on the
# arc, so the speed runs on the accelerometer between GNSS fixes (no shipped scenario makes the
# filter lean on its IMU prediction alone).
extends: ../../bench/scenarios/paper_arc.yaml
name: paper_arc_encoder_dropout
description: the arc to (4.20, 4.14), the encoders silent from 8 s to 18 s
faults:
  - {target: encoders, mode: dropout, at: 8 s, for: 10 s}
