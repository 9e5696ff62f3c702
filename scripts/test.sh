#!/usr/bin/env bash
# Builds Manipulator Studio and runs every test: the layer check, the release build (GUI tests
# under Xvfb, a design campaign on a real single-node Slurm started by the test), the core
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer, a build without the optional
# libraries, the installed programs and the Debian package (scripts/package.sh), and 30 s of
# fuzzing for each file reader. Installs the Debian packages it needs.
set -euo pipefail
cd "$(dirname "$0")/.."

# Each stage's start time, so a CI log shows where the time goes.
stage() { echo "== $(date +%T) $*"; }

scripts/install-deps.sh

stage "the folders of core/ and of ui/ form the documented dependency graphs"
scripts/check-layers.sh
jobs=$(nproc)

stage "release build and all tests (the desktop application's under a virtual X server)"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --preset release -j "$jobs"

stage "installed programs, desktop files and the Debian package"
scripts/package.sh build/release

stage "core tests under ASan + UBSan"
cmake --preset asan >/dev/null
cmake --build --preset asan -j "$jobs"
ctest --preset asan -j "$jobs"

stage "core and CLI without the URDF and symbolic libraries: the fallback branches compile"
cmake --preset minimal >/dev/null
cmake --build --preset minimal -j "$jobs"

stage "fuzzing the project, URDF, campaign, catalogue and path readers, 30 s each"
scripts/fuzz.sh 30
stage "done"
