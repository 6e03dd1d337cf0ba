#!/usr/bin/env bash
# Prints which tests of the last ctest run in a build directory were skipped and why (the
# GTEST_SKIP message), grouped by reason. Used by scripts/run-cross-tests.sh after each emulated
# suite, so the CI log says what did not run under qemu-user.
# Usage: scripts/ctest-skips.sh BUILD_DIR [TITLE]
set -euo pipefail
log="${1:?usage: $0 BUILD_DIR [TITLE]}/Testing/Temporary/LastTest.log"
title=${2:-$1}
if [ ! -f "$log" ]; then echo "ctest-skips: no $log" >&2; exit 1; fi
awk -v title="$title" '
  /^[0-9]+\/[0-9]+ Testing: / { name = $0; sub(/^[0-9]+\/[0-9]+ Testing: /, "", name); sub(/  # GetParam.*/, "", name); grab = 0; next }
  /: Skipped$/ { grab = 1; msg = ""; next }
  grab && /^\[  SKIPPED \]/ { grab = 0; if (msg == "") msg = "(no message)"; if (!(msg in n)) order[++k] = msg; n[msg]++; tests[msg] = tests[msg] "\n      " name; total++; next }
  grab { if (msg == "") msg = $0; else if (length(msg) < 400) msg = msg " " $0; next }
  END {
    printf "=== [%s] %d test(s) skipped\n", title, total
    for (i = 1; i <= k; i++) printf "  %d skipped: %s%s\n", n[order[i]], order[i], tests[order[i]]
  }' "$log"
