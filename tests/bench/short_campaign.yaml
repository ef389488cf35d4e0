# The campaign tests' campaign (tests/bench/campaign_test.cpp): smoke_campaign.yaml's two seeds
# and three fault sets, plus each seed's golden run, on smoke.yaml cut to 45 s (smoke_45s.yaml):
# 8 runs, every fault window inside the run.
name: short_campaign
scenarios: [smoke_45s.yaml]
seeds: [1, 2]
tolerance: 0.10
fault_sets:
  - name: gnss_out_5s
    faults: [{target: gnss, mode: dropout, at: 15 s, for: 5 s}]
  - name: camera_out_3s
    faults: [{target: camera, mode: dropout, at: 12 s, for: 3 s}]
  - name: end_laser_stuck_at_serve
    faults: [{target: end_laser, mode: stuck, on: serve_start, for: 5 s}]
