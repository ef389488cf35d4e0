# smoke.yaml in real time against hil_fw_host --free-running: the stand-in for a board in the
# real-time tests (tests/bench/realtime/check_realtime.sh). The stand-in is a Linux process on
# the same shared 2-core VM as the bench, not a microcontroller, and this VM now and then runs
# neither for milliseconds (measured 2026-12-22: up to 28 ms, SCHED_FIFO or not; BENCHMARKS.md
# "Real time"). So the timing budgets here are that VM's, not a board's: they keep the checks
# judging the mission in real time without blaming the stand-in for the host's scheduler. A
# board keeps smoke.yaml's (cycles within 1 ms, latency 10 ms, loops under 2 ms).
extends: ../../../bench/scenarios/smoke.yaml
timing: realtime
# smoke.yaml's mission ends at 36 s and its Standby is judged 2 s later: 45 s judges every check
# in each of the four real-time runs, half of smoke.yaml's 90 (the test runs serially, alone).
duration: 45 s
firmware: exec:hil_fw_host --free-running
realtime:
  priority: 50          # SCHED_FIFO where permitted (root in CI); a message and normal scheduling where not
  lateness_budget: 2 ms # beyond it the bench's own lateness makes a timing measurement inconclusive
checks:
  cycles: {tolerance: 40 ms}
  latency: {max: 50 ms}
  loop_time: {max_us: 40000, max_overruns: 1000}  # LOOP_TIMING measures the host's scheduler here
  # A descheduled stand-in skips control cycles (counted as overruns) and their gyro integration:
  # measured mean heading error 0.0183 rad in one run against the reference estimator's 0.0091,
  # and a largest heading error of 0.067 rad in two runs (at 11.4 s and 27.2 s, no stall near).
  estimator: {heading_mean: 0.03, heading_margin: 0.015, heading_max: 0.12}
