#!/usr/bin/env bash
# The main job, headless, on the embedded default settings: installs what is needed, builds
# (Release) and runs the brain-steered stair climb (deploy/brain_stair.yaml) with the launcher —
# a simulated BMI user is calibrated (3 x ~5 min of cued imagery, streamed fast), the decoder
# trains on it, and the user steers the way-point of the first contact-adding step up, down and
# up while the whole-body controller and the Simbody plant climb the stair; planner, plant,
# decoder, controller and EEG source run as separate processes over DDS, in lockstep — then
# prints the run's summary (decoder, commands, way-point against the user's intention, FSM
# transitions, outcome, the paper's timing table measured in this run).
# Outputs (summaries, the model, the final plant state) go to the run folder, build/demo-run.
#   tools/run-demo.sh stair     the stair climb without a brain (deploy/stair_climb.yaml)
#   tools/run-demo.sh figure9   Figure 9 with a brain: the user lifts the foot over the kerb
#   tools/run-demo.sh bmi       the BMI demo: source, decoder and monitor, no robot
#   tools/run-demo.sh real-eeg  a PhysioNet subject's real EEG steers the robot (needs ../shared)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${MINDSTEP_BUILD_DIR:-$root/build}"
job="${1:-brain}"
case "$job" in
  brain|stair|figure9|bmi|real-eeg) ;;
  *)
    echo "usage: tools/run-demo.sh [brain|stair|figure9|bmi|real-eeg]" >&2
    exit 3
    ;;
esac
bash "$root/tools/install-deps.sh"
# MINDSTEP_ONLY= undoes a component restriction left in an existing build folder
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMINDSTEP_ONLY=
run_dir="${MINDSTEP_RUN_DIR:-$build/demo-run}"
mkdir -p "$run_dir"
brain_targets=(mindstep-launcher mindstep-planner mindstep-plant mindstep-controller
               mindstep-decoder mindstep-source mindstep-brain-report)
case "$job" in
  brain)
    cmake --build "$build" -j"$(nproc)" --target "${brain_targets[@]}"
    cd "$run_dir"
    "$build/bin/mindstep-launcher" "$root/deploy/brain_stair.yaml"
    exec "$build/bin/mindstep-brain-report" "$run_dir" --prefix brain_stair
    ;;
  figure9)
    cmake --build "$build" -j"$(nproc)" --target "${brain_targets[@]}"
    cd "$run_dir"
    "$build/bin/mindstep-launcher" "$root/deploy/brain_figure9.yaml"
    exec "$build/bin/mindstep-brain-report" "$run_dir" --prefix brain_kerb
    ;;
  real-eeg)
    cmake --build "$build" -j"$(nproc)" --target "${brain_targets[@]}"
    cd "$run_dir"
    "$build/bin/mindstep-launcher" "$root/deploy/brain_real_eeg.yaml"
    exec "$build/bin/mindstep-brain-report" "$run_dir" --prefix brain_real
    ;;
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
esac
