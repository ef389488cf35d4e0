# Sourced by the external checks that need a serial line: `pty_pair DIR A B` links DIR/A and
# DIR/B to the two ends of a raw socat pty pair and sets socat_pid; skips (exit 77) without socat.
pty_pair() {
  command -v socat >/dev/null || { echo "SKIP: socat is not installed"; exit 77; }
  socat pty,raw,echo=0,link="$1/$2" pty,raw,echo=0,link="$1/$3" 2>"$1/socat.log" &
  socat_pid=$!
  for _ in $(seq 100); do [ -e "$1/$2" ] && [ -e "$1/$3" ] && return 0; sleep 0.05; done
  echo "socat made no pty pair: $(cat "$1/socat.log")"
  exit 1
}
