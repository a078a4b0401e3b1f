#!/usr/bin/env python3
"""Validates every case.json and triangles.json an exec: run wrote under a report folder against
docs/case.schema.json and docs/triangles.schema.json (python3-jsonschema), checks the binary file
holds count records, and that the validators can fail (a broken copy must be rejected).

    validate_case_files.py DOCS_DIR REPORT_DIR"""
import glob
import json
import os
import sys

import jsonschema

docs, report = sys.argv[1:]
case_v = jsonschema.Draft202012Validator(json.load(open(os.path.join(docs, "case.schema.json"))))
tri_v = jsonschema.Draft202012Validator(json.load(open(os.path.join(docs, "triangles.schema.json"))))
cases = glob.glob(os.path.join(report, "cases", "**", "case.json"), recursive=True)
bad = []
if not cases:
    bad.append("no case.json under " + report)
for path in cases:
    case = json.load(open(path))
    bad += [f"{path}: {e.message}" for e in case_v.iter_errors(case)]
    tri = json.load(open(case["triangles"]))
    bad += [f"{case['triangles']}: {e.message}" for e in tri_v.iter_errors(tri)]
    data = os.path.join(os.path.dirname(case["triangles"]), tri["data"])
    if os.path.getsize(data) != tri["count"] * tri["record_bytes"]:
        bad.append(f"{data}: {os.path.getsize(data)} bytes for {tri['count']} records")
    if sum(o["triangle_count"] for o in tri["objects"]) != tri["count"] or (tri["width"], tri["height"]) != (case["width"], case["height"]):
        bad.append(f"{case['triangles']}: counts or size disagree with the case")
    broken = dict(tri, record_bytes=100)
    if tri_v.is_valid(broken) or case_v.is_valid(dict(case, mode="sideways")):
        bad.append("a schema accepted a broken file: it cannot fail")
for b in bad[:20]:
    print("invalid:", b)
print(f"{len(cases)} case files checked")
sys.exit(1 if bad else 0)
