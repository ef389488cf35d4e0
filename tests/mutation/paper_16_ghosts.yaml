# The mutation suite's own scenario: paper_16_balls.yaml with two false stereo detections per
# camera frame, so the firmware's ghost rejection and its sighting confirmation have work to do
# (the shipped scenarios' camera produces no ghost that reaches the disparity gate).
extends: ../../bench/scenarios/paper_16_balls.yaml
name: paper_16_ghosts
description: 16 scattered balls, two camera ghosts per frame throughout
faults:
  - {target: camera, mode: ghosts, magnitude: 2}
