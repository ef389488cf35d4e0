"""The README's scenario example does what the README says: the `windy_gnss` block, written as
windy.yaml beside the shipped scenarios, passes with the reference firmware (exit 0), and with
its `noise` key misspelt `nosie` it is refused before the run (exit 2) with the very message the
README quotes, up to its ellipsis.
Usage: /usr/bin/python3 readme_examples_test.py HILBENCH SOURCE_DIR"""
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile

hilbench, src = sys.argv[1], pathlib.Path(sys.argv[2])
readme = (src / "README.md").read_text()
section = readme[readme.index("**Change a scenario.**"):]
block = re.search(r"```yaml\n(.*?)```", section, re.S).group(1)
quoted = " ".join(re.search(r"`(windy\.yaml:[^`]*)`", section).group(1).split())  # the README wraps it
errors = []
with tempfile.TemporaryDirectory() as d:
    for f in (src / "bench" / "scenarios").glob("*.yaml"):
        shutil.copy(f, d)
    windy = pathlib.Path(d) / "windy.yaml"
    windy.write_text(block)
    run = subprocess.run([hilbench, "run", str(windy), "--quiet", "--record", "none", "--out", f"{d}/out"], capture_output=True, text=True,
                         timeout=300)
    if run.returncode != 0:
        reason = re.search(r'"reason": "([^"]*)"', (pathlib.Path(d) / "out" / "report.json").read_text())
        errors.append(f"the README's example exits {run.returncode}: {reason.group(1) if reason else run.stderr}")
    windy.write_text(block.replace("noise:", "nosie:", 1))
    check = subprocess.run([hilbench, "check", "windy.yaml"], capture_output=True, text=True, cwd=d, timeout=60)
    said = check.stderr.strip().removeprefix("hilbench: ")
    if check.returncode != 2:
        errors.append(f"the misspelt example exits {check.returncode}, the README says 2")
    if not said.startswith(quoted.split("…")[0]):
        errors.append(f"the misspelt example says '{said}', the README quotes '{quoted}'")
if errors:
    print("FAIL: " + "\nFAIL: ".join(errors))
    sys.exit(1)
print("PASS: the README's windy_gnss example passes, and its typo gives the message the README quotes")
