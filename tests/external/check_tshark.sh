#!/usr/bin/env bash
# tshark decodes hilbench's pcapng (LINKTYPE_CAN_SOCKETCAN): interface, ID, length, the
# extended/remote/FD bit-rate-switch flags and data of every frame must match frames.jsonl.
# Usage: check_tshark.sh frames.pcapng frames.jsonl
set -euo pipefail
pcap=$1 jsonl=$2
command -v tshark >/dev/null || { echo "SKIP: tshark is not installed"; exit 77; }
# Classic frames have an RTR flag and no BRS field; FD frames the other way round.
got=$(tshark -r "$pcap" -T fields -E separator=' ' -e frame.interface_name -e can.id -e can.len \
        -e can.flags.xtd -e can.flags.rtr -e canfd.flags.brs -e data.data 2>/dev/null)
want=$(/usr/bin/python3 -c '
import json, sys
for line in open(sys.argv[1]):
    f = json.loads(line)
    rtr = "" if f["fd"] else str(int(f["rtr"]))
    brs = str(int(f["brs"])) if f["fd"] else ""
    data = "00" * f["len"] if f["rtr"] else f["data"].lower()  # a remote frame: len zero bytes
    print(f["channel"], f["id"], f["len"], int(f["extended"]), rtr, brs, data)
' "$jsonl")
# tshark prints no data field for an empty payload: normalise trailing spaces.
norm() { sed -e 's/  */ /g' -e 's/ *$//'; }
if diff <(norm <<<"$got") <(norm <<<"$want") >/tmp/tshark_diff.$$; then
  echo "tshark $(tshark --version | head -1 | awk '{print $3}'): $(wc -l <<<"$got") frames match"
  rm -f /tmp/tshark_diff.$$
else
  echo "tshark disagrees with hilbench:"; head -20 /tmp/tshark_diff.$$; rm -f /tmp/tshark_diff.$$; exit 1
fi
