#!/usr/bin/env bash
# The test command: install what is missing, build with warnings as errors, run the unit tests;
# then build the debug preset (AddressSanitizer + UndefinedBehaviorSanitizer) and run the same
# unit tests under it. The debug test preset sets ASAN_OPTIONS and UBSAN_OPTIONS so that any
# sanitizer report (memory error, leak, undefined behaviour) ends the process with exit code 86
# and fails its test (docs/RELIABILITY.md).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh" ci
cd "$here"
ctest --preset ci
"$here/scripts/setup.sh" debug
ctest --preset debug -j "$(nproc)"
