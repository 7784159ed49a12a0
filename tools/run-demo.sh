#!/usr/bin/env bash
# The main job, headless, on the embedded default settings: installs what is needed, builds
# (Release) and runs the BMI demo deployment (deploy/bmi_demo.yaml) with the launcher — source,
# decoder and monitor as separate processes over DDS — then prints the monitor's summary.
# Outputs (the trained decoder model) go to the run folder, by default build/demo-run.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${MINDSTEP_BUILD_DIR:-$root/build}"
bash "$root/tools/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)" --target mindstep-launcher mindstep-source mindstep-decoder mindstep-bmi-monitor
run_dir="${MINDSTEP_RUN_DIR:-$build/demo-run}"
mkdir -p "$run_dir"
cd "$run_dir"
exec "$build/bin/mindstep-launcher" "$root/deploy/bmi_demo.yaml" "$@"
