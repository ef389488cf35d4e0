#!/usr/bin/env bash
# Runs check_python_can_slcan.py against hil_link_echo over a socat pty pair.
# Usage: check_python_can_slcan.sh HIL_LINK_ECHO
set -uo pipefail
echo_tool=$1
here=$(dirname "$0")
. "$here/pty_pair.sh"
/usr/bin/python3 -c 'import can, serial' 2>/dev/null || { echo "SKIP: python3-can / python3-serial missing"; exit 77; }
dir=$(mktemp -d) socat_pid= echo_pid=
trap 'kill $socat_pid $echo_pid 2>/dev/null; rm -rf "$dir"' EXIT
pty_pair "$dir" py hil
count=200
timeout 60 "$echo_tool" "slcan://$dir/hil?role=device" --count $count --idle-ms 10000 &
echo_pid=$!
timeout 60 /usr/bin/python3 "$here/check_python_can_slcan.py" "$dir/py" $count
py=$?
wait $echo_pid
hil=$?
[ $py -eq 0 ] && [ $hil -eq 0 ] || { echo "python-can exit $py, hil_link_echo exit $hil"; cat "$dir/socat.log"; exit 1; }
