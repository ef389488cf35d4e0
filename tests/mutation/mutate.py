#!/usr/bin/python3
"""The bench's own mutation suite: seeds one-line bugs into a copy of firmware/core, rebuilds the
host firmware (hil_fw_host) and runs it under the unmutated bench, to measure whether the bench's
checks catch what a firmware developer could plausibly get wrong.

Standard library only (Debian's /usr/bin/python3). The mutants are in tests/mutation/mutants.txt
(its header describes the format). Each worker owns a copy of the source tree and a CMake build
directory under --work, reused across mutants and across runs, so a mutant costs the recompile of
the file it touches (and of the one the previous mutant touched, restored) and a relink. Results
are cached in --work/results.json under a key that covers the mutant, the firmware sources, the
scenarios and the bench binary: a rerun only runs what changed (--fresh runs everything).

Exit status: 0 done (and at least --min-caught caught by the intended check), 1 below
--min-caught, 2 the list no longer applies to the sources (drift) or is malformed, 3 the
unmutated firmware fails a scenario the suite uses, a mutant does not build, or a run errs.
"""

import argparse
import concurrent.futures
import hashlib
import json
import os
import pathlib
import queue
import re
import shutil
import subprocess
import sys
import threading
import time

HERE = pathlib.Path(__file__).resolve().parent
SOURCE = HERE.parent.parent
FIELDS = ("file", "from", "to", "scenario", "seed", "expect", "why")
# The top-level paths a firmware build does not need; everything else is copied to a worker.
SKIP_TOP = {".git", "out", "node_modules"}


class ListError(Exception):
    pass


def parse_mutants(path):
    """Blocks of `key: value` lines under an `[id]` header; '#' lines are comments."""
    mutants, cur = [], None
    for n, raw in enumerate(path.read_text().splitlines(), 1):
        line = raw.rstrip()
        if not line or line.lstrip().startswith("#"):
            continue
        m = re.fullmatch(r"\[([a-z0-9][a-z0-9_-]*)\]", line)
        if m:
            cur = {"id": m.group(1), "line": n}
            mutants.append(cur)
            continue
        m = re.fullmatch(r"([a-z]+):(?: (.*))?", line)
        if not m or cur is None or m.group(1) not in FIELDS:
            raise ListError(f"{path}:{n}: expected '[id]' or one of {', '.join(FIELDS)} as 'key: value'")
        if m.group(1) in cur:
            raise ListError(f"{path}:{n}: {m.group(1)} given twice for mutant {cur['id']}")
        cur[m.group(1)] = m.group(2) or ""
    ids = set()
    for mu in mutants:
        missing = [f for f in FIELDS if f not in mu]
        if missing:
            raise ListError(f"{path}:{mu['line']}: mutant {mu['id']} lacks {', '.join(missing)}")
        if mu["id"] in ids:
            raise ListError(f"{path}:{mu['line']}: mutant id {mu['id']} used twice")
        ids.add(mu["id"])
        mu["seed"] = int(mu["seed"])
    return mutants


def known_checks(src):
    """The check names the bench has (kName in bench/checks/*_check.hpp), plus 'verdict'."""
    names = {"verdict"}
    for hpp in (src / "bench" / "checks").glob("*_check.hpp"):
        names.update(re.findall(r'kName\s*=\s*"([a-z_]+)"', hpp.read_text()))
    return names


def validate(mutants, src):
    """Every mutant still applies: its text occurs exactly once, and its scenario and check exist."""
    problems, checks = [], known_checks(src)
    for mu in mutants:
        f = src / mu["file"]
        if not mu["file"].startswith("firmware/core/") or not f.is_file():
            problems.append(f"mutant {mu['id']}: {mu['file']} is not a file under firmware/core/")
            continue
        text = f.read_text()
        count = text.count(mu["from"])
        if count == 0:
            problems.append(f"mutant {mu['id']}: its original text is not in {mu['file']}: {mu['from']!r}")
        elif count > 1:
            problems.append(f"mutant {mu['id']}: its original text occurs {count} times in {mu['file']}: {mu['from']!r}")
        if mu["from"] == mu["to"]:
            problems.append(f"mutant {mu['id']}: its replacement changes nothing")
        if not (src / mu["scenario"]).is_file():
            problems.append(f"mutant {mu['id']}: scenario {mu['scenario']} does not exist")
        if mu["expect"] not in checks and mu["expect"] != "equivalent":
            problems.append(f"mutant {mu['id']}: expects '{mu['expect']}', not a check of bench/checks ({', '.join(sorted(checks))})")
    return problems


def source_files(src):
    """Tracked and untracked-but-not-ignored files, so a worker sees uncommitted edits too."""
    try:
        out = subprocess.run(["git", "-C", str(src), "ls-files", "-co", "--exclude-standard", "-z"],
                             check=True, capture_output=True).stdout.decode()
        files = [p for p in out.split("\0") if p]
    except (OSError, subprocess.CalledProcessError):
        files = [str(p.relative_to(src)) for p in src.rglob("*") if p.is_file()]
    return sorted(p for p in files if p.split("/")[0] not in SKIP_TOP and not p.startswith("build")
                  and (src / p).is_file())


def digest(paths):
    h = hashlib.sha256()
    for p in paths:
        h.update(str(p).encode() + b"\0")
        h.update(pathlib.Path(p).read_bytes())
    return h.hexdigest()


class Worker:
    """A source copy and its build directory; builds only hil_fw_host."""

    def __init__(self, root, index, files, build_jobs, build_timeout):
        self.dir = root / f"w{index}"
        self.src = self.dir / "src"
        self.bld = self.dir / "build"
        self.files, self.build_jobs, self.build_timeout = files, build_jobs, build_timeout
        self.host = self.bld / "firmware" / "targets" / "host" / "hil_fw_host"

    def sync(self):
        """Copies only files whose bytes differ, so unchanged files keep their mtimes and ninja
        rebuilds nothing for them; removes files the source no longer has."""
        wanted = set(self.files)
        for rel in self.files:
            a, b = SOURCE / rel, self.src / rel
            data = a.read_bytes()
            if not b.is_file() or b.read_bytes() != data:
                b.parent.mkdir(parents=True, exist_ok=True)
                b.write_bytes(data)
                shutil.copymode(a, b)
        if self.src.is_dir():
            for p in self.src.rglob("*"):
                if p.is_file() and str(p.relative_to(self.src)) not in wanted:
                    p.unlink()

    def build(self, log):
        cmds = []
        if not (self.bld / "build.ninja").is_file():
            cmds.append(["cmake", "-S", str(self.src), "-B", str(self.bld), "-G", "Ninja",
                         "-DCMAKE_BUILD_TYPE=RelWithDebInfo", "-DHIL_BUILD_TESTS=OFF", "-DHIL_BUILD_PERF=OFF"])
        cmds.append(["cmake", "--build", str(self.bld), "--target", "hil_fw_host", "-j", str(self.build_jobs)])
        with open(log, "w") as out:
            for c in cmds:
                try:
                    r = subprocess.run(c, stdout=out, stderr=subprocess.STDOUT, timeout=self.build_timeout)
                except subprocess.TimeoutExpired:
                    return f"build timed out after {self.build_timeout} s"
                if r.returncode != 0:
                    return f"build failed (log: {log})"
        return None


def run_bench(bench, host, scenario, seed, out, timeout):
    """One hilbench run; returns (verdict, failed checks, note, hash of frames.log)."""
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    cmd = [str(bench), "run", str(SOURCE / scenario), "--seed", str(seed), "--firmware", f"exec:{host}",
           "--out", str(out), "--quiet"]
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return "timeout", [], f"no result within {timeout} s", ""
    report = out / "report.json"
    if r.returncode not in (0, 1) or not report.is_file():
        return "error", [], f"hilbench exit {r.returncode}: {(r.stderr or r.stdout).strip()[-300:]}", ""
    data = json.loads(report.read_text())
    failed = [c["name"] for c in data.get("checks", []) if not c.get("passed")]
    frames = out / "frames.log"
    frames_hash = hashlib.sha256(frames.read_bytes()).hexdigest() if frames.is_file() else ""
    return data["verdict"], failed, data.get("reason", ""), frames_hash


def judge(mu, verdict, failed, identical):
    """(caught by the intended check?, the line's text). `identical`: the run's frames.log equals
    the unmutated run's, i.e. the scenario never reached the mutated code (or the mutant is
    equivalent there): no check could have caught it, which a new scenario, not a check, fixes."""
    exp = mu["expect"]
    if exp == "equivalent":  # claimed to change nothing the bench can see: verified, not trusted
        if verdict == "pass" and identical:
            return False, "equivalent (frames identical to the unmutated run)"
        return False, f"NOT EQUIVALENT: verdict {verdict}{', failed ' + ', '.join(failed) if failed else ''}, frames {'identical' if identical else 'differ'}"
    if verdict == "pass":
        return False, "MISSED (frames identical to the unmutated run)" if identical else "MISSED"
    if verdict in ("hang", "crash"):
        if exp == "verdict":
            return True, f"caught by verdict ({verdict})"
        return False, f"caught by verdict {verdict} (expected {exp})"
    if verdict == "fail" and failed:
        also = [c for c in failed if c != exp]
        tail = f" (also {', '.join(also)})" if also else ""
        if exp in failed:
            return True, f"caught by {exp}{tail}"
        return False, f"caught by {failed[0]} (expected {exp}){' (also ' + ', '.join(failed[1:]) + ')' if failed[1:] else ''}"
    return False, f"ERROR: verdict {verdict}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--bench", default=str(SOURCE / "build" / "tools" / "hilbench"), help="the unmutated hilbench")
    ap.add_argument("--work", default=None, help="worker dirs and the result cache (default: next to --bench, ../mutation)")
    ap.add_argument("--list", default=str(HERE / "mutants.txt"))
    ap.add_argument("--jobs", type=int, default=2, help="workers (each builds and runs one mutant at a time)")
    ap.add_argument("--build-jobs", type=int, default=1, help="ninja -j per worker")
    ap.add_argument("--only", default="", help="comma-separated mutant ids (all are still checked to apply)")
    ap.add_argument("--check-only", action="store_true", help="only check that every mutant applies")
    ap.add_argument("--fresh", action="store_true", help="ignore cached results")
    ap.add_argument("--run-timeout", type=int, default=240, help="seconds per hilbench run")
    ap.add_argument("--build-timeout", type=int, default=1200, help="seconds per build (the first builds the dependencies)")
    ap.add_argument("--deadline", type=int, default=3000, help="seconds; mutants not started by then are not run")
    ap.add_argument("--min-caught", type=int, default=0, help="fail below this many caught by the intended check")
    args = ap.parse_args()
    t0 = time.monotonic()

    try:
        mutants = parse_mutants(pathlib.Path(args.list))
    except ListError as e:
        print(e, file=sys.stderr)
        return 2
    problems = validate(mutants, SOURCE)
    if problems:
        print("\n".join(problems), file=sys.stderr)
        return 2
    print(f"{len(mutants)} mutants, all apply")
    if args.check_only:
        return 0
    if args.only:
        ids = args.only.split(",")
        unknown = [i for i in ids if i not in {m["id"] for m in mutants}]
        if unknown:
            print(f"no such mutant: {', '.join(unknown)}", file=sys.stderr)
            return 2
        mutants = [m for m in mutants if m["id"] in ids]

    bench = pathlib.Path(args.bench).resolve()
    if not os.access(bench, os.X_OK):
        print(f"{bench}: no hilbench there (build it first)", file=sys.stderr)
        return 3
    work = pathlib.Path(args.work).resolve() if args.work else bench.parent.parent / "mutation"
    work.mkdir(parents=True, exist_ok=True)
    files = source_files(SOURCE)
    # What a result depends on: what hil_fw_host is built from, the scenarios (and what they
    # extend), this runner, the bench binary. The list itself is in each mutant's own key.
    built_from = ("firmware/", "firmware_iface/", "common/", "cmake/", "bench/scenarios/", "tests/mutation/")
    inputs = [SOURCE / p for p in files if (p.startswith(built_from) or p == "CMakeLists.txt")
              and p.endswith((".cpp", ".hpp", ".h", ".inc", ".dbc", ".yaml", ".py", ".cmake", "CMakeLists.txt"))]
    base_key = digest(inputs + [bench])
    cache_path = work / "results.json"
    cache = {} if args.fresh or not cache_path.is_file() else json.loads(cache_path.read_text())
    lock = threading.Lock()

    def remember(key, value):
        with lock:
            cache[key] = value
            cache_path.write_text(json.dumps(cache, indent=1, sort_keys=True))

    def key_of(mu):
        return hashlib.sha256((base_key + json.dumps(mu, sort_keys=True)).encode()).hexdigest()

    todo_base = sorted({(m["scenario"], m["seed"]) for m in mutants})
    todo_base = [b for b in todo_base if cache.get(f"baseline {b[0]} {b[1]}", {}).get("key") != base_key]
    todo_mut = [m for m in mutants if cache.get(m["id"], {}).get("key") != key_of(m)]
    nworkers = max(1, min(args.jobs, max(len(todo_base), len(todo_mut))))
    workers = [Worker(work, i, files, args.build_jobs, args.build_timeout) for i in range(nworkers)] if (todo_base or todo_mut) else []

    # The unmutated firmware first: each worker builds it (the dependencies on the first run).
    broken = []
    if workers:
        def prepare(w):
            w.sync()
            return w.build(w.dir / "build-unmutated.log")
        with concurrent.futures.ThreadPoolExecutor(len(workers)) as ex:
            for w, err in zip(workers, ex.map(prepare, workers)):
                if err:
                    print(f"unmutated firmware in {w.dir}: {err}", file=sys.stderr)
                    return 3
    pool = queue.Queue()
    for w in workers:
        pool.put(w)

    def baseline(b):
        w = pool.get()
        try:
            verdict, failed, note, frames = run_bench(bench, w.host, b[0], b[1], work / "baseline" / f"{pathlib.Path(b[0]).stem}-{b[1]}", args.run_timeout)
        finally:
            pool.put(w)
        remember(f"baseline {b[0]} {b[1]}", {"key": base_key, "verdict": verdict, "failed": failed, "note": note, "frames": frames})

    with concurrent.futures.ThreadPoolExecutor(max(1, len(workers))) as ex:
        list(ex.map(baseline, todo_base))
    for b in sorted({(m["scenario"], m["seed"]) for m in mutants}):
        r = cache[f"baseline {b[0]} {b[1]}"]
        if r["verdict"] != "pass":
            broken.append(f"baseline {b[0]} seed {b[1]}: the unmutated firmware gets {r['verdict']} "
                          f"({', '.join(r['failed']) or r['note']}); its mutants cannot be judged")
    if broken:
        print("\n".join(broken), file=sys.stderr)
        return 3

    def one(mu):
        if time.monotonic() - t0 > args.deadline:
            return
        w = pool.get()
        path = w.src / mu["file"]
        original = path.read_text()
        try:
            path.write_text(original.replace(mu["from"], mu["to"], 1))
            err = w.build(w.dir / f"build-{mu['id']}.log")
            if err:
                result = {"caught": False, "line": f"ERROR: {err}"}
            else:
                verdict, failed, note, frames = run_bench(bench, w.host, mu["scenario"], mu["seed"], work / "runs" / mu["id"], args.run_timeout)
                identical = frames != "" and frames == cache[f"baseline {mu['scenario']} {mu['seed']}"]["frames"]
                caught, line = judge(mu, verdict, failed, identical)
                result = {"caught": caught, "line": line, "verdict": verdict, "failed": failed, "note": note}
        finally:
            path.write_text(original)  # its next build recompiles it unmutated
            pool.put(w)
        remember(mu["id"], dict(result, key=key_of(mu), seconds=round(time.monotonic() - t0)))

    with concurrent.futures.ThreadPoolExecutor(max(1, len(workers))) as ex:
        list(ex.map(one, todo_mut))

    caught = errors = equivalent = 0
    width = max(len(m["id"]) for m in mutants)
    for mu in mutants:
        r = cache.get(mu["id"])
        if r is None or r.get("key") != key_of(mu):
            line = "NOT RUN (deadline)"
            errors += 1
        else:
            line = r["line"]
            caught += r["caught"]
            equivalent += line.startswith("equivalent")
            errors += line.startswith("ERROR")
        print(f"{mu['id']:<{width}}  {line}")
    judged = len(mutants) - equivalent
    print(f"score: {caught}/{judged} caught by the intended check ({100.0 * caught / max(1, judged):.0f} %), "
          f"{equivalent} of {len(mutants)} mutants equivalent on their scenario (verified: frames identical), {time.monotonic() - t0:.0f} s")
    if errors:
        print(f"{errors} mutants did not build, run or finish", file=sys.stderr)
        return 3
    if caught < args.min_caught:
        print(f"below the floor: {caught} < {args.min_caught} caught", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
