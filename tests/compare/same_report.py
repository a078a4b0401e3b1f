#!/usr/bin/env python3
"""Compares two report.json files, ignoring what differs between runs of the same cases: the
backends' timings (ms).  Prints the first differences.  Usage: same_report.py A B"""
import json
import sys


def strip_times(value):
    if isinstance(value, dict):
        return {k: (None if k == "ms" else strip_times(v)) for k, v in value.items()}
    if isinstance(value, list):
        return [strip_times(v) for v in value]
    return value


def differences(a, b, path="", out=None):
    out = [] if out is None else out
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            if key not in a or key not in b:
                out.append(f"{path}.{key}: only in {'B' if key not in a else 'A'}")
            else:
                differences(a[key], b[key], f"{path}.{key}", out)
    elif isinstance(a, list) and isinstance(b, list) and len(a) == len(b):
        for i, (x, y) in enumerate(zip(a, b)):
            differences(x, y, f"{path}[{i}]", out)
    elif a != b:
        out.append(f"{path}: {json.dumps(a)[:80]} != {json.dumps(b)[:80]}")
    return out


a, b = (strip_times(json.load(open(p))) for p in sys.argv[1:3])
found = differences(a, b)
for line in found[:20]:
    print("same_report:", line)
print("same_report:", f"{len(found)} differences" if found else "equal apart from timings")
sys.exit(1 if found else 0)
