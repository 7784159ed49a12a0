#!/usr/bin/env bash
# The main job, headless, on the embedded default settings: installs what is needed, builds
# (Release) and runs the stair-climbing deployment (deploy/stair_climb.yaml) with the launcher —
# the Simbody plant and the whole-body controller as separate processes over DDS, in lockstep —
# then prints the controller's summary (outcome, timings, final CoM and soles).
# Outputs (run summary, final plant state) go to the run folder, by default build/demo-run.
# `tools/run-demo.sh bmi` runs the BMI demo (deploy/bmi_demo.yaml) instead.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${MINDSTEP_BUILD_DIR:-$root/build}"
job="${1:-stair}"
bash "$root/tools/install-deps.sh"
# MINDSTEP_ONLY= undoes a component restriction left in an existing build folder
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMINDSTEP_ONLY=
run_dir="${MINDSTEP_RUN_DIR:-$build/demo-run}"
mkdir -p "$run_dir"
case "$job" in
  stair)
    cmake --build "$build" -j"$(nproc)" --target mindstep-launcher mindstep-plant mindstep-controller
    cd "$run_dir"
    "$build/bin/mindstep-launcher" "$root/deploy/stair_climb.yaml"
    echo "--- run summary ($run_dir/stair_summary.yaml) ---"
    cat stair_summary.yaml
    ;;
  bmi)
    cmake --build "$build" -j"$(nproc)" --target mindstep-launcher mindstep-source mindstep-decoder mindstep-bmi-monitor
    cd "$run_dir"
    exec "$build/bin/mindstep-launcher" "$root/deploy/bmi_demo.yaml"
    ;;
  *)
    echo "usage: tools/run-demo.sh [stair|bmi]" >&2
    exit 3
    ;;
esac
