#!/usr/bin/env bash
# Prints which tests of a ctest run were skipped and why (the GTEST_SKIP message), grouped by
# reason, from the JUnit file that run wrote (ctest --output-junit FILE). Used by
# scripts/run-cross-tests.sh after each emulated suite, so the CI log says what did not run under
# qemu-user. (The JUnit file belongs to that one run; Testing/Temporary/LastTest.log is rewritten
# by any later ctest in the same build directory.)
# Usage: scripts/ctest-skips.sh JUNIT_XML [TITLE]
set -euo pipefail
junit=${1:?usage: $0 JUNIT_XML [TITLE]}
title=${2:-$junit}
if [ ! -f "$junit" ]; then echo "ctest-skips: no $junit" >&2; exit 1; fi
exec python3 - "$junit" "$title" <<'EOF'
import re, sys, xml.etree.ElementTree as ET
junit, title = sys.argv[1], sys.argv[2]
groups = {}
for case in ET.parse(junit).getroot().iter("testcase"):
    if case.find("skipped") is None:
        continue
    out = case.findtext("system-out") or ""
    m = re.search(r": Skipped\n(.*?)\n?\[  SKIPPED \]", out, re.S)
    reason = " ".join(m.group(1).split()) if m and m.group(1).strip() else "(no message)"
    name = re.sub(r"  # GetParam.*", "", case.get("name", "?"))
    groups.setdefault(reason, []).append(name)
total = sum(len(v) for v in groups.values())
print(f"=== [{title}] {total} test(s) skipped")
for reason, names in groups.items():
    print(f"  {len(names)} skipped: {reason}")
    for n in names:
        print(f"      {n}")
EOF
