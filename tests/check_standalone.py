#!/usr/bin/env python3
"""The project stands on its own: its README commands run from a copy of the tree that has
nothing beside it, and read nothing outside it.

usage: check_standalone.py SOURCE_DIR FE2DEM_BINARY

1. The tree (git's tracked and untracked-but-not-ignored files, or the whole folder less
   build outputs without git) is copied to TMP/fe2dem, so TMP/shared does not exist.
2. No file of the copy names the folder beside the project ("../" + "shared"), this
   script excepted.
3. Every concrete command of the README's ```sh blocks that runs the binary, directly or
   with mpirun (placeholders such as INPUT.yaml skipped; the slow one below too), runs in the copy with the options of its deck's "# test:"
   line (the small sizes of the Inputs test), under strace: it must succeed, and no path
   it opens or probes may lie outside the copy under TMP, or in the folder beside the
   original source tree.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import tempfile

SRC = os.path.abspath(sys.argv[1])
BINARY = os.path.abspath(sys.argv[2])
BESIDE = "../" + "shared"  # spelled in two parts so that the check does not find itself
# The diagnosis of a synthesized dataset takes minutes even small; the Diagnose tests cover
# it. Commands that need the output of a skipped one are skipped with it.
SLOW = ("diagnose out/synthetic_wall_friction",)


def tree_files():
    try:
        out = subprocess.run(["git", "-C", SRC, "ls-files", "-z", "--cached", "--others",
                              "--exclude-standard"], check=True, capture_output=True).stdout
        return [f for f in out.decode().split("\0") if f and os.path.isfile(os.path.join(SRC, f))]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for d, dirs, names in os.walk(SRC):
            dirs[:] = [x for x in dirs if x not in (".git", "out") and not x.startswith("build")]
            files += [os.path.relpath(os.path.join(d, n), SRC) for n in names]
        return files


def readme_commands(readme):
    text = open(readme, encoding="utf-8").read()
    cmds = []
    for block in re.findall(r"```sh\n(.*?)```", text, re.S):
        for line in block.splitlines():
            line = line.split("  #")[0].strip()
            if re.match(r"(mpirun -np \d+ )?build/apps/fe2dem ", line) and not re.search(r"\b[A-Z][A-Z_]*\.(yaml|csv|json|h5)\b|\bDIR\b", line):
                cmds.append(line)
    return cmds


def test_options(copy, cmd):
    """The "# test:" options of the deck a command runs (its first .yaml argument)."""
    for word in shlex.split(cmd.split("&&")[0]):
        if word.endswith(".yaml") and os.path.isfile(os.path.join(copy, word)):
            for line in open(os.path.join(copy, word), encoding="utf-8"):
                if line.startswith("# test:"):
                    return line[len("# test:"):].strip()
    return ""


def main():
    failures = []
    tmp = tempfile.mkdtemp(prefix="fe2dem_standalone_")
    copy = os.path.join(tmp, "fe2dem")
    try:
        for f in tree_files():
            os.makedirs(os.path.join(copy, os.path.dirname(f)), exist_ok=True)
            shutil.copy2(os.path.join(SRC, f), os.path.join(copy, f))
        me = os.path.relpath(os.path.abspath(__file__), SRC)
        for f in tree_files():
            if f == me:
                continue
            try:
                if BESIDE in open(os.path.join(copy, f), encoding="utf-8", errors="ignore").read():
                    failures.append(f"{f}: names the folder beside the project ({BESIDE})")
            except OSError as e:
                failures.append(f"{f}: unreadable ({e})")

        beside_src = os.path.normpath(os.path.join(SRC, BESIDE))
        cmds = readme_commands(os.path.join(copy, "README.md"))
        if len(cmds) < 5:
            failures.append(f"README.md: only {len(cmds)} runnable commands found")
        env = dict(os.environ, MPLBACKEND="Agg", OMPI_ALLOW_RUN_AS_ROOT="1",
                   OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMPI_MCA_rmaps_base_oversubscribe="1")
        for k, cmd in enumerate(cmds):
            if any(("build/apps/fe2dem " + s) in cmd for s in SLOW):
                print(f"skipped (slow, covered by the Diagnose tests): {cmd}")
                continue
            opts = test_options(copy, cmd)
            first, *rest = cmd.split("&&")
            first = first.strip().replace("build/apps/fe2dem", shlex.quote(BINARY), 1)
            if opts:
                first += " --quiet " + opts if " --out " in first else " " + opts
            line = " && ".join([first] + [r.strip().replace("scripts/", "/usr/bin/python3 scripts/", 1)
                                          if r.strip().startswith("scripts/") else r.strip() for r in rest])
            trace = os.path.join(tmp, f"trace_{k}.txt")
            run = subprocess.run(["strace", "-f", "-qq", "-e", "trace=%file", "-o", trace, "bash", "-c", line],
                                 cwd=copy, env=env, capture_output=True, text=True, timeout=600)
            if run.returncode != 0:
                failures.append(f"`{cmd}` failed in the copy (rc {run.returncode}):\n{run.stdout[-2000:]}{run.stderr[-2000:]}")
                continue
            outside = set()
            for t in open(trace, encoding="utf-8", errors="ignore"):
                for p in re.findall(r'"((?:/|\.\./)[^"]*)"', t):
                    a = os.path.normpath(p if os.path.isabs(p) else os.path.join(copy, p))
                    if (a.startswith(tmp + os.sep) and not a.startswith(copy + os.sep) and a != copy
                            and not os.path.basename(a).startswith("trace_")) \
                            or a == beside_src or a.startswith(beside_src + os.sep):
                        outside.add(a)
            if outside:
                failures.append(f"`{cmd}` reads outside the project: {sorted(outside)[:5]}")
            print(f"ok: {cmd}" + (f"  (test options: {opts})" if opts else ""))
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL: " + f)
    print(f"standalone: {len(cmds)} README commands, {len(failures)} problems")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
