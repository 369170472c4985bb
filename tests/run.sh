#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, configures, builds and runs the whole test suite.
# Exits non-zero on any failure. Usage: tests/run.sh [build-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
source tests/deps.sh
ensure_packages
dir="${1:-build}"
build_project "$dir"
status=0
meson test -C "$dir" --print-errorlogs --num-processes 2 || status=$?
# A plain summary line that any CI log reader understands.
/usr/bin/python3 - "$dir/meson-logs/testlog.json" <<'PY'
import json, sys
passed = failed = skipped = 0
with open(sys.argv[1]) as f:
    for line in f:
        r = json.loads(line)["result"]
        if r == "OK": passed += 1
        elif r == "SKIP": skipped += 1
        else: failed += 1
print(f"{passed} passed, {failed} failed, {skipped} skipped")
PY
exit $status
