#!/usr/bin/python3
"""Runs the malformed-input corpus (corpus.jsonl, written by make_corpus.py) through the CLI.
Every case must end as a clean error: exit status 1 with "fe2dem: error:" (no crash, no
signal, no internal error, no hang past the time limit, no run out of the memory limit),
a message that names the input file and the key or line the case spoils (and no source
location: that is for FE2DEM_VERBOSE=1), and no output
touched (an --out folder that held a file holds that file alone, unchanged; a report that
existed is unchanged; nothing left beside them).

Usage: check_corpus.py FE2DEM [--jobs N] [--summary FILE.json] [--only COMMAND]"""
import argparse
import base64
import functools
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TIME_LIMIT_S = 60
MEMORY_LIMIT = 4 << 30
TABLE_COMMANDS = ("mold-check", "units-check")
SENTINEL = "an earlier run's output\n"


def limit_memory():
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


@functools.lru_cache(maxsize=None)
def sanitized(fe2dem):
    """Whether fe2dem is an AddressSanitizer build (scripts/test --sanitize)."""
    with open(fe2dem, "rb") as f:
        return b"__asan_init" in f.read()


def limits(fe2dem):
    """(preexec_fn, environment) that hold a case to the memory limit. AddressSanitizer
    reserves terabytes of shadow address space, so an ASan build gets the same limit on its
    resident memory from ASan itself instead of one on its address space."""
    if not sanitized(fe2dem):
        return limit_memory, None
    env = dict(os.environ)
    env["ASAN_OPTIONS"] = f"detect_leaks=0:hard_rss_limit_mb={MEMORY_LIMIT >> 20}"
    return None, env


def snapshot(folder):
    out = {}
    for root, dirs, files in os.walk(folder):
        for name in dirs + files:
            p = os.path.join(root, name)
            rel = os.path.relpath(p, folder)
            out[rel] = open(p, "rb").read() if os.path.isfile(p) else None
    return out


def run_case(fe2dem, case, scratch):
    work = os.path.join(scratch, f"case{case['case']:04d}")
    inputs = os.path.join(work, "inputs")
    os.makedirs(inputs)
    path = os.path.join(inputs, case["input"])
    if "base64" in case:
        open(path, "wb").write(base64.b64decode(case["base64"]))
    else:
        open(path, "w", encoding="utf-8").write(case["text"])
    for name, source in case["beside"].items():
        shutil.copy(os.path.join(ROOT, source), os.path.join(inputs, name))
    if case["command"] in TABLE_COMMANDS:
        out = os.path.join(work, "report.json")
        open(out, "w").write(SENTINEL)
    else:
        out = os.path.join(work, "out")
        os.makedirs(out)
        open(os.path.join(out, "keep.txt"), "w").write(SENTINEL)
    before = snapshot(work)
    cmd = [fe2dem, case["command"], path, "--out", out] + case["options"]
    problems = []
    try:
        preexec, env = limits(fe2dem)
        p = subprocess.run(cmd, cwd=work, capture_output=True, timeout=TIME_LIMIT_S, preexec_fn=preexec, env=env)
        rc, err = p.returncode, p.stderr.decode("utf-8", errors="replace")
    except subprocess.TimeoutExpired as e:
        rc, err = None, (e.stderr or b"").decode("utf-8", errors="replace")
        problems.append("hang")
    if rc is not None:
        if rc < 0:
            problems.append(f"crash (signal {-rc})")
        elif rc == 0:
            problems.append("accepted")
        elif "fe2dem: internal error" in err:
            problems.append("internal error")
        elif "fe2dem: error:" not in err:
            problems.append(f"exit {rc} without a clean error")
    if not problems:
        missing = [w for w in case["must_name"] if w not in err]
        if missing:
            problems.append("message lacks " + ", ".join(repr(w) for w in missing))
        if "[check failed:" in err:
            problems.append("developer suffix (source location) in the message")
    if snapshot(work) != before:
        problems.append("output touched")
    try:
        err.encode("utf-8")
    except UnicodeEncodeError:
        problems.append("message not UTF-8")
    shutil.rmtree(work, ignore_errors=True)
    return {"case": case["case"], "command": case["command"], "what": case["what"], "problems": problems,
            "message": err.strip().splitlines()[-1] if err.strip() else ""}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("fe2dem")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--summary")
    ap.add_argument("--only")
    a = ap.parse_args()
    cases = [json.loads(l) for l in open(os.path.join(HERE, "corpus.jsonl"))]
    if a.only:
        cases = [c for c in cases if c["command"] == a.only]
    scratch = tempfile.mkdtemp(prefix="fe2dem_corpus_")
    try:
        with ThreadPoolExecutor(a.jobs) as pool:
            results = list(pool.map(lambda c: run_case(os.path.abspath(a.fe2dem), c, scratch), cases))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    bad = [r for r in results if r["problems"]]
    by = {}
    for r in results:
        s = by.setdefault(r["command"], {"cases": 0, "failed": 0})
        s["cases"] += 1
        s["failed"] += bool(r["problems"])
    kinds = {}
    for r in bad:
        for p in r["problems"]:
            k = p.split(" (")[0].split(" lacks")[0]
            kinds[k] = kinds.get(k, 0) + 1
    for r in bad:
        print(f"case {r['case']:4d} {r['command']:11s} {r['what']}: {'; '.join(r['problems'])}\n    {r['message'][:300]}")
    print(f"{len(results)} cases, {len(bad)} failed " + json.dumps(kinds) + "; per command " + json.dumps(by))
    if a.summary:
        json.dump({"cases": len(results), "failed": len(bad), "kinds": kinds, "per_command": by,
                   "failures": bad}, open(a.summary, "w"), indent=1)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
