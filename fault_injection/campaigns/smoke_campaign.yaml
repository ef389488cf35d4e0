# A small campaign for tests and the throughput benchmark: the smoke scenario (three balls), two
# seeds, three fault sets, plus the golden run of each seed: 8 runs of ~0.2 s each.
name: smoke_campaign
scenarios: [../../bench/scenarios/smoke.yaml]
seeds: [1, 2]
tolerance: 0.10
fault_sets:
  - name: gnss_out_5s
    faults: [{target: gnss, mode: dropout, at: 15 s, for: 5 s}]
  - name: camera_out_3s
    faults: [{target: camera, mode: dropout, at: 12 s, for: 3 s}]
  - name: end_laser_stuck_at_serve
    faults: [{target: end_laser, mode: stuck, on: serve_start, for: 5 s}]
