#!/usr/bin/env bash
# tshark decodes hilbench's pcapng (LINKTYPE_CAN_SOCKETCAN): interface, ID, length and data of
# every frame must match frames.jsonl. Usage: check_tshark.sh frames.pcapng frames.jsonl
set -euo pipefail
pcap=$1 jsonl=$2
command -v tshark >/dev/null || { echo "SKIP: tshark is not installed"; exit 77; }
got=$(tshark -r "$pcap" -T fields -E separator=' ' -e frame.interface_name -e can.id -e can.len -e data.data 2>/dev/null)
want=$(/usr/bin/python3 -c '
import json, sys
for line in open(sys.argv[1]):
    f = json.loads(line)
    print(f["channel"], f["id"], len(f["data"]) // 2, f["data"].lower())
' "$jsonl")
# tshark prints no data field for an empty payload: normalise trailing spaces.
if diff <(sed 's/ *$//' <<<"$got") <(sed 's/ *$//' <<<"$want") >/tmp/tshark_diff.$$; then
  echo "tshark $(tshark --version | head -1 | awk '{print $3}'): $(wc -l <<<"$got") frames match"
  rm -f /tmp/tshark_diff.$$
else
  echo "tshark disagrees with hilbench:"; head -20 /tmp/tshark_diff.$$; rm -f /tmp/tshark_diff.$$; exit 1
fi
