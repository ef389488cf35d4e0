# smoke.yaml for 45 s: its mission ends at 36 s and its Standby is judged 2 s later, so every
# check still judges; the campaign tests run it dozens of times (short_campaign.yaml), under the
# sanitizers too, where a 90 s run takes several seconds.
extends: ../../bench/scenarios/smoke.yaml
duration: 45 s
