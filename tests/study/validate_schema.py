#!/usr/bin/env python3
"""Validates a study.json against docs/study.schema.json with python3-jsonschema, and checks that
the validator can fail: the same report with one count made negative must be rejected."""
import json
import sys

import jsonschema

schema_path, report_path = sys.argv[1], sys.argv[2]
schema = json.load(open(schema_path))
report = json.load(open(report_path))
validator = jsonschema.Draft202012Validator(schema)
errors = list(validator.iter_errors(report))
for e in errors[:10]:
    print("invalid:", "/".join(map(str, e.absolute_path)), e.message)
if errors:
    sys.exit(1)
broken = json.loads(json.dumps(report))
broken["scenes"][0]["points"][0]["wrong"] = -1
if validator.is_valid(broken):
    print("the schema accepted a negative count: it cannot fail")
    sys.exit(1)
print("study.json is valid against", schema_path)
