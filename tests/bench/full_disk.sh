#!/usr/bin/env bash
# A full disk and a read-only --out: hilbench run ends with a clear error naming the file it
# could not write and exit status 2 or 3 — never a crash, a hang, a pass, or a half-written
# report.json. Needs root to mount small tmpfs file systems; skips (77) where it cannot.
#   full_disk.sh HILBENCH SOURCE_DIR
set -u
hilbench=$1 src=$2
mnt=$(mktemp -d)
trap 'umount "$mnt/full" "$mnt/ro" 2>/dev/null; rm -rf "$mnt"' EXIT
mkdir -p "$mnt/full" "$mnt/ro"
if ! mount -t tmpfs -o size=1m tmpfs "$mnt/full" 2>/dev/null || ! mount -t tmpfs -o ro,size=1m tmpfs "$mnt/ro" 2>/dev/null; then
  echo "SKIP: cannot mount a tmpfs here (needs root)"; exit 77
fi
status=0
for case in full ro; do
  out=$mnt/$case/run
  timeout 120 "$hilbench" run "$src/bench/scenarios/smoke.yaml" --out "$out" --quiet > "$mnt/$case.stdout" 2> "$mnt/$case.stderr"
  rc=$?
  err=$(cat "$mnt/$case.stderr")
  echo "$case: exit $rc: $err"
  if [ $rc -ne 2 ] && [ $rc -ne 3 ]; then echo "FAIL ($case): exit $rc, not 2 or 3"; status=1; fi
  if ! grep -q "$out" <<<"$err"; then echo "FAIL ($case): the error does not name the file"; status=1; fi
  if grep -q "internal error" <<<"$err"; then echo "FAIL ($case): the user's disk is called an internal error"; status=1; fi
  if [ -e "$out/report.json" ] && ! python3 -c "import json,sys; json.load(open(sys.argv[1]))" "$out/report.json"; then
    echo "FAIL ($case): report.json is half-written"; status=1
  fi
  if ls "$out"/*.part >/dev/null 2>&1; then echo "FAIL ($case): a temporary file is left behind"; status=1; fi
done
[ $status -eq 0 ] && echo "PASS: a full disk and a read-only --out give a clear error and no half-written report"
exit $status
