#!/usr/bin/env python3
"""Fails when a Catch2 test name cannot run under ctest.

catch_discover_tests passes each name to the test binary as its filter, and CMake splits
a name at ';' (a list separator): such a test matches nothing, runs nothing and passes.
A name starting with '~' or '"' is a Catch filter expression, not a name. Usage:
check_test_names.py TESTS_DIR
"""
import pathlib
import re
import sys

NAME = re.compile(r'TEST_CASE\(\s*"((?:[^"\\]|\\.)*)"', re.S)

bad = []
for path in sorted(pathlib.Path(sys.argv[1]).rglob("*.cpp")):
    text = path.read_text(encoding="utf-8")
    for match in NAME.finditer(text):
        name = match.group(1)
        if ";" in name or name[:1] in ("~", '"'):
            line = text.count("\n", 0, match.start()) + 1
            bad.append(f"{path}:{line}: test name {name!r} cannot run under ctest (';' splits it, "
                       "a leading '~' or '\"' is a filter): rename it")
for message in bad:
    print(message, file=sys.stderr)
names = sum(len(NAME.findall(p.read_text(encoding="utf-8"))) for p in pathlib.Path(sys.argv[1]).rglob("*.cpp"))
print(f"{names} test names checked, {len(bad)} that ctest cannot run")
sys.exit(1 if bad else 0)
