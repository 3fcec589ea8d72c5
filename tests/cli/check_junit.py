#!/usr/bin/python3
"""granref validate --junit's file against its validate.json (ctest cli_validate_junit).

    check_junit.py JUNIT.xml VALIDATE.json

The XML must parse; one testsuite; tests, failures, errors and skipped must
be the counts of its testcases; every check of validate.json one testcase
(classname the case, name the quantity), failed exactly when the JSON says,
its failure message naming expected, measured, deviation, tolerance and its
text the basis; a case not run one skipped testcase with the reason.
"""
import json
import sys
import xml.etree.ElementTree as ET


def main(xml_path, json_path):
    root = ET.parse(xml_path).getroot()
    assert root.tag == "testsuites", root.tag
    suites = list(root)
    assert len(suites) == 1 and suites[0].tag == "testsuite", [s.tag for s in suites]
    suite = suites[0]
    cases = list(suite)
    count = {k: 0 for k in ("failure", "error", "skipped")}
    for c in cases:
        assert c.tag == "testcase" and c.get("classname") and c.get("name"), c.attrib
        for child in c:
            count[child.tag] += 1
    for key, attr in (("failure", "failures"), ("error", "errors"), ("skipped", "skipped")):
        assert int(suite.get(attr)) == count[key], (attr, suite.get(attr), count[key])
    assert int(suite.get("tests")) == len(cases), (suite.get("tests"), len(cases))
    report = json.load(open(json_path))
    by_name = {(c.get("classname"), c.get("name")): c for c in cases}
    n = 0
    for case in report["cases"]:
        if "not_run" in case:
            tc = by_name[(case["name"], "(not run)")]
            assert tc.find("skipped") is not None and case["not_run"] in tc.find("skipped").get("message")
            continue
        for check in case["checks"]:
            tc = by_name[(case["name"], check["quantity"])]
            failure = tc.find("failure")
            assert (failure is None) == check["pass"], (case["name"], check["quantity"])
            if failure is not None:
                msg = failure.get("message")
                for word in ("expected", "measured", "deviation", "tolerance"):
                    assert word in msg, (word, msg)
                assert "basis: " + check["basis"] in failure.text, failure.text
            n += 1
    print(f"{xml_path}: {len(cases)} testcases ({count['failure']} failed, {count['skipped']} skipped), "
          f"{n} checks of {json_path} each one testcase")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
