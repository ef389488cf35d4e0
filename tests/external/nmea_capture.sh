# Sourced by the NMEA checks: `capture_nmea HILBENCH SOURCE_DIR DIR [YAML]` runs smoke.yaml for 20 s with
# sensors.gnss.nmea_port on one end of a socat pty pair (tests/external/pty_pair.sh) and `cat` on
# the other, leaving DIR/capture.nmea and the run's DIR/out/{frames.log,report.json}. Sets
# socat_pid; 20 s is too short for smoke's mission, so only a run that did not end is an error.
# YAML: more of the scenario (a faults: section), appended as it is.
capture_nmea() {
  local bench=$1 src=$2 dir=$3 more=${4:-} rc cat_pid
  pty_pair "$dir" reader gnss
  timeout 60 cat "$dir/reader" > "$dir/capture.nmea" 2>/dev/null &
  cat_pid=$!
  cat > "$dir/nmea.yaml" <<YAML
extends: $src/bench/scenarios/smoke.yaml
name: smoke_nmea
duration: 20 s
sensors:
  gnss: {nmea_port: $dir/gnss, nmea_sentences: [GGA, RMC, VTG]}
$more
YAML
  timeout 120 "$bench" run "$dir/nmea.yaml" --out "$dir/out" --quiet
  rc=$?
  sleep 0.5  # what socat still carries
  kill "$cat_pid" 2>/dev/null
  [ $rc -le 1 ] && [ -f "$dir/out/report.json" ] || { echo "hilbench exit $rc"; exit 1; }
}
