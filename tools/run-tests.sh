#!/usr/bin/env bash
# Installs what is needed, builds (Release) and runs the whole test suite with CTest.
# Usage: tools/run-tests.sh [extra ctest arguments]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${MINDSTEP_BUILD_DIR:-$root/build}"
bash "$root/tools/install-deps.sh"
# MINDSTEP_ONLY= undoes a component restriction left in an existing build folder
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMINDSTEP_ONLY=
cmake --build "$build" -j"$(nproc)"
ctest --test-dir "$build" --output-on-failure -j"$(nproc)" "$@"
