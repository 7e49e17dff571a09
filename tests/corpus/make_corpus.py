#!/usr/bin/python3
"""Writes the malformed-input corpus: every case is a valid base input (base/, or an input
or table of the repository) with one mutation that no reader may accept - a number that is
text, not finite, a list or a map; a name that is a map; an unknown or misspelt key; a key
given twice; a file that is empty, not YAML or not UTF-8; a table cell that is text or not
finite, a missing column, a short row; a value the physics or the machine rule out. The cases go to corpus.jsonl, one a line: the command, the mutated file's text (base64
where it is not UTF-8), the base files it needs beside it, and the words its error must
contain (the file and the key or line). check_corpus.py runs them.

Deterministic (no random draws): running it again writes the same files.
Usage: tests/corpus/make_corpus.py   (needs python3-yaml; the corpus is committed, so the
suite does not)"""
import base64
import copy
import json
import math
import os
import sys

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

# command, base file (from the repository root), the files it needs beside it (name: from
# the repository root), extra options
YAML_INPUTS = [
    ("dem", "tests/corpus/base/dem.yaml", {}, ["--quiet"]),
    ("macro", "tests/corpus/base/macro.yaml", {"hardening.csv": "data/thesis/table7_camclay_hardening.csv"}, ["--quiet"]),
    ("mix", "inputs/mixes/dense_bitumen.yaml", {}, []),
    ("diagnose", "tests/corpus/base/dataset.yaml", {}, ["--quiet"]),
    ("probe", "tests/corpus/base/probe.yaml", {"rve_sample.yaml": "tests/corpus/base/rve_sample.yaml"}, ["--quiet"]),
]
TABLE_INPUTS = [("mold-check", "data/thesis/table1_lab_compaction.csv"),
                ("units-check", "data/thesis/table6_dem_parameters.csv")]


def leaves(node, path=()):
    """(path, value) of every scalar, depth first in the file's order."""
    if isinstance(node, dict):
        for k, v in node.items():
            yield from leaves(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from leaves(v, path + (i,))
    else:
        yield path, node


def maps(node, path=()):
    if isinstance(node, dict):
        yield path, node
        for k, v in node.items():
            yield from maps(v, path + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from maps(v, path + (i,))


def at(node, path):
    for p in path:
        node = node[p]
    return node


def key_of(path):
    """The innermost map key on a path (a list element is named by its list's key)."""
    for p in reversed(path):
        if isinstance(p, str):
            return p
    return None


def dotted(path):
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else ("." if out else "") + p
    return out


def yaml_mutations(doc):
    """(what, mutated document or raw text, key the error must name)."""
    out = []
    for path, v in leaves(doc):
        key = key_of(path)
        if isinstance(v, bool):
            kinds = [("text", "maybe")]
        elif isinstance(v, (int, float)):
            kinds = [("text", "abc"), ("nan", math.nan), ("inf", math.inf), ("list", [1, 2])]
        elif isinstance(v, str):
            kinds = [("map", {"x": 1})]
        else:
            continue
        for what, new in kinds:
            d = copy.deepcopy(doc)
            at(d, path[:-1])[path[-1]] = new
            out.append((f"{dotted(path)} {what}", d, key))
    for path, m in maps(doc):
        d = copy.deepcopy(doc)
        at(d, path)["unknown_key"] = 1
        out.append((f"{dotted(path) or 'top'} unknown key", d, "unknown_key"))
        for k in list(m):
            d = copy.deepcopy(doc)
            mm = at(d, path)
            items = [(k2 + "_typo" if k2 == k else k2, v2) for k2, v2 in mm.items()]
            mm.clear()
            mm.update(items)
            out.append((f"{dotted(path + (k,))} misspelt", d, k + "_typo"))
    # A top-level key given again at the end of the file (a block appended to a deck).
    for k, v in doc.items():
        text = dump(doc) + f"{k}: {json.dumps(v)}\n"
        out.append((f"{k} twice", text, k))
    return out


# Plausible values that the physics or the machine rule out (a box in mm given as m, a step
# count no run can make, a mesh beyond the memory): (command, path, value, key to name).
LIMITS = [
    ("dem", ("boundary", "walls", "box"), [30, 30, 30], "box"),
    ("dem", ("boundary", "walls", "box"), [1e200, 1e200, 1e200], "box"),
    ("dem", ("boundary", "walls", "box"), [1e308, 1e308, 1e308], "box"),
    ("dem", ("sample", "generate", "count"), 100000000, "100000000"),
    ("dem", ("run", "dt"), 1e-20, "dt"),
    ("dem", ("stages", 0, "duration"), 1e15, "duration"),
    ("dem", ("sample", "generate", "radius", "uniform"), [2, 4], "radius"),
    ("macro", ("mesh", "box", "cells"), [300, 300, 300], "cells"),
    ("macro", ("mesh", "box", "cells"), [100000, 100000, 100000], "cells"),
    ("macro", ("mesh", "box", "upper"), [0.1, 0.1, 1e300], "upper"),
]


def limit_mutations(command, doc):
    out = []
    for c, path, value, key in LIMITS:
        if c != command:
            continue
        d = copy.deepcopy(doc)
        at(d, path[:-1])[path[-1]] = value
        out.append((f"{dotted(path)} = {value}", d, key))
    return out


def dump(doc):
    return yaml.safe_dump(doc, default_flow_style=None, sort_keys=False, width=100, allow_unicode=True)


def whole_file_mutations(doc):
    first = next(iter(doc))
    return [("empty file", "", None), ("not YAML", "{{{ : ]\n", None), ("a list, not a map", "- 1\n- 2\n", None),
            ("not UTF-8", dump(doc).replace(f"{first}:", f"{first}:", 1).encode() + b"\nname2: \xff\xfe\n", None)]


def table_mutations(text):
    lines = text.splitlines(keepends=True)
    body = [i for i, l in enumerate(lines) if l.strip() and not l.startswith("#")]
    header, rows = body[0], body[1:]
    cols = lines[header].rstrip("\n").split(",")
    out = []

    def numeric(cell):
        try:
            float(cell)
            return True
        except ValueError:
            return False

    for r in rows[:3]:
        cells = lines[r].rstrip("\n").split(",")
        for c, cell in enumerate(cells):
            if not numeric(cell):
                continue
            for what, new in (("text", "abc"), ("nan", "nan"), ("inf", "inf"), ("empty", "")):
                m = list(lines)
                cc = list(cells)
                cc[c] = new
                m[r] = ",".join(cc) + "\n"
                out.append((f"line {r + 1} {cols[c]} {what}", "".join(m), f":{r + 1}"))
        m = list(lines)
        m[r] = ",".join(cells[:-1]) + "\n"
        out.append((f"line {r + 1} short row", "".join(m), f":{r + 1}"))
    for c, col in enumerate(cols):
        m = list(lines)
        cc = list(cols)
        cc[c] = col + "_typo"
        m[header] = ",".join(cc) + "\n"
        out.append((f"column {col} missing", "".join(m), col))
    out.append(("empty file", "", None))
    out.append(("header only", "".join(lines[:header + 1]), None))
    return out


def main():
    cases = []

    def add(command, what, content, must, base, extra, beside=None):
        name = os.path.basename(base)
        case = {"case": len(cases), "command": command, "what": what, "input": name, "beside": beside or {},
                "options": extra, "must_name": [name] + ([must] if must else [])}
        if isinstance(content, bytes):
            case["base64"] = base64.b64encode(content).decode()
        else:
            case["text"] = content
        cases.append(case)

    for command, base, beside, extra in YAML_INPUTS:
        doc = yaml.safe_load(open(os.path.join(ROOT, base)))
        for what, d, key in yaml_mutations(doc) + limit_mutations(command, doc) + whole_file_mutations(doc):
            add(command, what, d if isinstance(d, (str, bytes)) else dump(d), key, base, extra, beside)
    for command, base in TABLE_INPUTS:
        for what, content, must in table_mutations(open(os.path.join(ROOT, base)).read()):
            add(command, what, content, must, base, [])
    with open(os.path.join(HERE, "corpus.jsonl"), "w") as f:
        for c in cases:
            f.write(json.dumps(c, ensure_ascii=False) + "\n")
    counts = {}
    for c in cases:
        counts[c["command"]] = counts.get(c["command"], 0) + 1
    print(f"{len(cases)} cases: " + ", ".join(f"{k} {v}" for k, v in counts.items()))


if __name__ == "__main__":
    if len(sys.argv) != 1:
        sys.exit(__doc__)
    main()
