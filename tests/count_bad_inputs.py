#!/usr/bin/env python3
"""Counts the bad inputs the test suite tries, by kind (files, frames, logs, command-line values).

    python3 tests/count_bad_inputs.py [--list]

A case is counted in each Qt Test function (a 4-space-indented `void name()` of a test class):
  - a data-driven function counts one case per QTest::newRow of its `name_data()`, if the
    function itself is a bad-input one (name below) or asserts an error;
  - otherwise every error assertion in its body is one case: a call of the suite's
    error-expecting helpers (expectError, expectBadInput, expectLogError), a
    QVERIFY_THROWS_EXCEPTION / QVERIFY_EXCEPTION_THROWN of InputError, invalid_argument or a
    bad name's std::exception, an injected I/O failure (gs::io::failNthCall), a row of a
    BadCase table;
  - otherwise a function whose name says it feeds bad input (BAD_NAME) is one case.
The kind comes from the file (KIND_OF_FILE, default "files": documents, models, data sets and
the disk), with a few functions of mixed files placed by name (KIND_OF_FUNCTION). Fuzz targets
are not counted here (their executions are in docs/measurements/2026-12-18-fuzzing.md).
--list prints every counted function with its count, for checking.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent

BAD_NAME = re.compile(
    r"(reject|refus|bad|malformed|invalid|wrong|missing|duplicate|empty[A-Z]|tooMany|tooFew|"
    r"truncat|garbage|oversized|nonIncreasing|equalT|semicolon|syntax|NotA|DoesNot|^nan|Nan|"
    r"odeError|random|falseHeader|outOfRange|negative|broken|unreachable|unknown|diverg|"
    r"Overflow|fail|ErrorsAre|IsAnError|LargeError|[sS]yntaxError|lockout|Capped|TimeOut|"
    r"RateLimited|Dropped|fullDisk|stale|corrupt|"
    r"Crash|Busy|NeedsToken|tokenRequired|faulty|Faulty|BlowUp)")
# Exceptions of bad input (InputError; invalid_argument for values a caller passed on; a bad
# name); not those of API misuse in the tests (out_of_range of a column lookup, logic_error).
ERROR_ASSERT = re.compile(
    r"\b(expectError|expectBadInput|expectLogError|failNthCall)\s*\(|"
    r"\b(QVERIFY_THROWS_EXCEPTION|QVERIFY_EXCEPTION_THROWN)\s*\(\s*"
    r"(gs::InputError|InputError|std::invalid_argument|std::exception)\b")
KIND_OF_FILE = {
    "cli/": "command-line values",
    "link/test_record_full_disk.cpp": "files",
    "link/test_robot_record.cpp": "files",
    "link/": "frames",
    "ident/test_bench_log.cpp": "logs",
    "cli/test_cli_bench.cpp": "logs",
}
KIND_OF_FUNCTION = {
    "tokenFileOthersCanReadIsRefused": "files",
    "tokenFromFileAndEnvironment": "command-line values",
    # bad files handed to the CLI
    "malformedGaitFile": "files",
    "brokenRobotInModel": "files",
    "missingDataSet": "files",
    "malformedMeasurement": "files",
}


def kind_of(rel, function):
    if function in KIND_OF_FUNCTION:
        return KIND_OF_FUNCTION[function]
    for prefix in sorted(KIND_OF_FILE, key=len, reverse=True):
        if rel.startswith(prefix):
            return KIND_OF_FILE[prefix]
    return "files"


def functions(text):
    """(name, body) of each 4-space-indented `void name() {` up to the next one."""
    starts = [(m.start(), m.group(1)) for m in
              re.finditer(r"^    void ([A-Za-z0-9_]+)\(\)\s*\{", text, re.M)]
    for i, (pos, name) in enumerate(starts):
        end = starts[i + 1][0] if i + 1 < len(starts) else len(text)
        yield name, text[pos:end]


def bad_case_rows(body):
    """Rows of a `std::vector<BadCase> cases = { {...}, ... };` table."""
    m = re.search(r"std::vector<BadCase>\s+\w+\s*=\s*\{(.*?)\n        \};", body, re.S)
    return len(re.findall(r"^            \{\"", m.group(1), re.M)) if m else 0


def count_file(path):
    text = path.read_text(encoding="utf-8", errors="replace")
    bodies = dict(functions(text))
    for name, body in bodies.items():
        if name.endswith("_data") or name in ("initTestCase", "cleanup", "init",
                                               "cleanupTestCase"):
            continue
        asserts = len(ERROR_ASSERT.findall(body)) + bad_case_rows(body)
        rows = len(re.findall(r"QTest::newRow", bodies.get(name + "_data", "")))
        named_bad = bool(BAD_NAME.search(name))
        if rows and (named_bad or asserts):
            yield name, rows
        elif asserts:
            yield name, asserts
        elif named_bad:
            yield name, 1


def main():
    listing = "--list" in sys.argv
    totals = {}
    for path in sorted(ROOT.rglob("test_*.cpp")):
        rel = path.relative_to(ROOT).as_posix()
        for name, n in count_file(path):
            kind = kind_of(rel, name)
            totals[kind] = totals.get(kind, 0) + n
            if listing:
                print(f"{n:4d}  {kind:20s} {rel}::{name}")
    for kind in ("files", "frames", "logs", "command-line values"):
        print(f"{kind}: {totals.get(kind, 0)}")
    print(f"total: {sum(totals.values())}")


if __name__ == "__main__":
    main()
