#!/usr/bin/env python3
"""Checks a `raster compare --junit` file against the run's report.json: well-formed XML in the
JUnit form CI reporters read, one <testcase> per case in the report's order, a <failure> exactly
on the cases over their thresholds (its message the class counts), the suite's counts equal to
report.json's summary.  Usage: check_junit.py REPORT_JSON JUNIT_XML"""
import json
import sys
import xml.etree.ElementTree as ET


def main(report_path, junit_path):
    report = json.load(open(report_path))
    root = ET.parse(junit_path).getroot()  # raises on XML that is not well-formed
    problems = []
    if root.tag != "testsuites":
        problems.append(f"root element is <{root.tag}>, not <testsuites>")
    suites = root.findall("testsuite")
    if len(suites) != 1:
        problems.append(f"{len(suites)} <testsuite> elements, expected 1")
    summary = report["summary"]
    for element in [root] + suites:
        for attribute, want in (("tests", summary["cases"]), ("failures", summary["failed"]), ("errors", 0)):
            if element.get(attribute) != str(want):
                problems.append(f"<{element.tag}> {attribute}={element.get(attribute)!r}, report.json says {want}")
        float(element.get("time"))
    cases = [c for s in suites for c in s.findall("testcase")]
    if len(cases) != len(report["cases"]):
        problems.append(f"{len(cases)} test cases, report.json has {len(report['cases'])}")
    for xml_case, case in zip(cases, report["cases"]):
        if xml_case.get("name") != case["name"]:
            problems.append(f"test case {xml_case.get('name')!r} where report.json has {case['name']!r}")
        if not xml_case.get("classname", "").endswith("." + case["scene"]):
            problems.append(f"{case['name']}: classname {xml_case.get('classname')!r} does not name its scene")
        float(xml_case.get("time"))
        failures = xml_case.findall("failure")
        if case["passed"] != (not failures):
            problems.append(f"{case['name']}: passed={case['passed']} but {len(failures)} <failure> elements")
        for failure in failures:
            message = failure.get("message", "")
            for name, stats in case["classes"].items():
                if f"{name} {stats['pixels']}" not in message:
                    problems.append(f"{case['name']}: failure message {message!r} lacks '{name} {stats['pixels']}'")
            for line in case["failures"]:
                if line not in (failure.text or ""):
                    problems.append(f"{case['name']}: failure text lacks {line!r}")
    for p in problems:
        print("check_junit:", p)
    print(f"check_junit: {len(cases)} test cases, {summary['failed']} failures:", "FAIL" if problems else "ok")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:]))
