#!/usr/bin/python3
"""Summarises the JUnit XML files of gtest and rostest runs.

Usage: summarize_tests.py RESULTS_DIR [EXTRA_LINES_FILE]
Prints one line per result file, the failures with their messages, and as its last line
`N passed, N failed` (`, N skipped` when any). Exit status 1 when anything failed or when
no result was found.
"""
import glob
import os
import sys
import xml.etree.ElementTree as ET


def main():
    results = sys.argv[1]
    passed = failed = skipped = 0
    failures = []
    files = sorted(glob.glob(os.path.join(results, "**", "*.xml"), recursive=True))
    for path in files:
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError as e:
            failed += 1
            failures.append((os.path.basename(path), "unreadable result file: %s" % e))
            continue
        cases = root.iter("testcase")
        p = f = s = 0
        for case in cases:
            bad = case.find("failure")
            if bad is None:
                bad = case.find("error")
            if bad is not None:
                f += 1
                text = (bad.get("message") or "") + "\n" + (bad.text or "")
                failures.append(("%s.%s" % (case.get("classname"), case.get("name")), text.strip()))
            elif case.find("skipped") is not None or case.get("status") == "notrun":
                s += 1
            else:
                p += 1
        if os.path.basename(path).startswith("rostest-"):
            # rostest's own file wraps the checker's gtest file (rosunit-*.xml), which holds
            # the real test cases: count only its failures (e.g. a checker that never ran).
            p = s = 0
        passed, failed, skipped = passed + p, failed + f, skipped + s
        name = os.path.relpath(path, results)
        print("%-70s %4d passed %4d failed%s" % (name, p, f, " %d skipped" % s if s else ""))
    if len(sys.argv) > 2 and os.path.exists(sys.argv[2]):
        # Checks run outside gtest/rostest: lines "PASS name" / "FAIL name: why".
        for line in open(sys.argv[2]):
            line = line.strip()
            if line.startswith("PASS "):
                passed += 1
                print("%-70s    1 passed    0 failed" % line[5:])
            elif line.startswith("FAIL "):
                failed += 1
                failures.append((line[5:].split(":")[0], line[5:]))
                print("%-70s    0 passed    1 failed" % line[5:].split(":")[0])
    for name, text in failures:
        print("\nFAILED %s\n%s" % (name, "\n".join(text.splitlines()[:30])))
    if not files:
        print("no test results found in %s" % results)
        failed += 1
    tail = "%d passed, %d failed" % (passed, failed)
    if skipped:
        tail += ", %d skipped" % skipped
    print(tail)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
