#!/usr/bin/python3
"""kill -9 and --restart leave the record an uninterrupted run leaves. Runs a deck once to
the end (the reference), then again into another folder, killed with SIGKILL as soon as it
has written a checkpoint drawn at random (seeded) from the first half of the reference's;
restarts it from the last checkpoint the killed run left, with --out the same folder, and
compares every file: CSV, XDMF and text byte for byte, JSON equal apart from the timing
fields and `restarted_from`, HDF5 every dataset equal. The checkpoints written before the
restart point lived in the killed run's staging folder, which the restarted run removes:
they are the only reference files the restarted folder may lack.
Usage: check_kill_restart.py FE2DEM dem|macro DECK SEED [fe2dem options...]"""
import json
import os
import random
import re
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np

binary, command, deck, seed = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
options = sys.argv[5:]
TIMING = {"elapsed_s", "particle_steps_per_s", "timing_s", "restarted_from"}


def run(out, *extra):
    return [binary, command, deck, "--out", out, "--quiet", *options, *extra]


def checkpoints(folder):
    """{step: file name} of the checkpoint_NNN.h5 files in `folder`."""
    found = {}
    for name in os.listdir(folder):
        m = re.fullmatch(r"checkpoint_(\d+)\.h5", name)
        if m:
            found[int(m.group(1))] = name
    return found


def without_timing(x):
    if isinstance(x, dict):
        return {k: without_timing(v) for k, v in x.items() if k not in TIMING}
    if isinstance(x, list):
        return [without_timing(v) for v in x]
    return x


def json_diff(a, b, path=""):
    """The key paths where two JSON values differ (the first few)."""
    if isinstance(a, dict) and isinstance(b, dict):
        return [d for k in sorted(set(a) | set(b)) for d in json_diff(a.get(k), b.get(k), f"{path}.{k}")][:5]
    if isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        return [d for i, (x, y) in enumerate(zip(a, b)) for d in json_diff(x, y, f"{path}[{i}]")][:5]
    return [] if a == b else [f"{path}: {json.dumps(a)[:60]} vs {json.dumps(b)[:60]}"]


def datasets(path):
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def same_hdf5(a, b):
    da, db = datasets(a), datasets(b)
    if da.keys() != db.keys():
        return f"datasets differ: {sorted(set(da) ^ set(db))[:5]}"
    for k in da:
        x, y = da[k], db[k]
        if isinstance(x, (np.ndarray, np.number)) and np.asarray(x).dtype.kind in "fiu":
            # NaN (a stage without a growth target) equals NaN
            if np.shape(x) != np.shape(y) or not np.array_equal(x, y, equal_nan=np.asarray(x).dtype.kind == "f"):
                return f"dataset {k} differs"
        elif x != y:
            return f"dataset {k} differs"
    return None


with tempfile.TemporaryDirectory() as tmp:
    ref, out = os.path.join(tmp, "ref"), os.path.join(tmp, "run")
    subprocess.run(run(ref), check=True)
    ref_ckpts = checkpoints(ref)
    steps = sorted(ref_ckpts)
    assert len(steps) >= 2, f"the deck writes {len(steps)} checkpoints: give it checkpoint_every"
    target = random.Random(seed).choice(steps[: max(1, len(steps) // 2)])

    # Killed with SIGKILL once its staging folder holds the drawn checkpoint.
    proc = subprocess.Popen(run(out), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    staging = None
    while proc.poll() is None:
        parts = [d for d in os.listdir(out) if d.startswith(".partial-")] if os.path.isdir(out) else []
        if parts and os.path.exists(os.path.join(out, parts[0], ref_ckpts[target])):
            staging = os.path.join(out, parts[0])
            os.kill(proc.pid, signal.SIGKILL)
            break
        time.sleep(0.002)
    proc.wait()
    assert staging is not None, "the run ended before the drawn checkpoint: give the deck more steps"
    left = checkpoints(staging)
    restart_step = max(left)
    assert restart_step < steps[-1], "killed after the last checkpoint"
    subprocess.run(run(out, "--restart", os.path.join(staging, left[restart_step])), check=True)

    assert not [d for d in os.listdir(out) if d.startswith(".partial-")], "a staging folder was left"
    problems, compared = [], 0
    for name in sorted(os.listdir(ref)):
        a, b = os.path.join(ref, name), os.path.join(out, name)
        m = re.fullmatch(r"checkpoint_(\d+)\.h5", name)
        if m and int(m.group(1)) <= restart_step and not os.path.exists(b):
            continue  # written before the restart point, in the killed run's staging folder
        if not os.path.exists(b):
            problems.append(f"{name}: missing after the restart")
            continue
        compared += 1
        if name.endswith(".h5"):
            why = same_hdf5(a, b)
            if why:
                problems.append(f"{name}: {why}")
        elif name.endswith(".json"):
            diff = json_diff(without_timing(json.load(open(a))), without_timing(json.load(open(b))))
            if diff:
                problems.append(f"{name}: differs beyond its timing fields at {'; '.join(diff)}")
        elif os.path.isfile(a) and open(a, "rb").read() != open(b, "rb").read():
            problems.append(f"{name}: differs")
    extra = sorted(set(os.listdir(out)) - set(os.listdir(ref)))
    if extra:
        problems.append(f"files the reference does not have: {extra}")
    assert not problems, "\n".join(problems)
    print(f"kill-restart ok: {command} killed after checkpoint {target}, restarted from {restart_step} "
          f"of {steps[-1]}; {compared} files equal to the uninterrupted run's")
