#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: install what is missing, build (Release) and run the
# sphereflake speed-vs-accuracy report. The table goes to the screen; data and charts go to the
# folder given by --out (default: report/ in the checkout). Extra arguments go to rayproof-report.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake --workflow --preset report
exec build/release/tools/report/rayproof-report "$@"
