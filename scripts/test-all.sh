#!/usr/bin/env bash
# Every test, as CI runs it: install what is missing, then build and test with GCC, with Clang,
# under ASan+UBSan, and run the seeded, time-bounded libFuzzer targets.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
start=$(date +%s)
for preset in ci-gcc ci-clang ci-asan ci-fuzz; do
  echo "=== workflow ${preset} ($(( $(date +%s) - start )) s so far) ==="
  cmake --workflow --preset "${preset}"
done
echo "=== all workflows passed in $(( $(date +%s) - start )) s ==="
