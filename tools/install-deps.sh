#!/usr/bin/env bash
# Installs every Debian 12 package that mindstep's build, tests, benchmarks and demo need.
# Idempotent: apt-get skips what is already installed. Run as root (or through sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  # DDS middleware and its IDL code generator (fastddsgen is a Java tool).
  libfastrtps-dev libfastcdr-dev libfoonathan-memory-dev fastddsgen fastdds-tools
  # Numerics, dynamics, geometry, optimisation.
  libeigen3-dev libsimbody-dev liburdfdom-dev liburdfdom-tools libfcl-dev libccd-dev
  libceres-dev libsuitesparse-dev
  # EEG file formats (EDF/EDF+/BDF/GDF).
  libbiosig-dev
  # Configuration, logging, command line.
  libyaml-cpp-dev libspdlog-dev libfmt-dev libcli11-dev
  # Tests and benchmarks; clang-format for the format check.
  libgtest-dev libgmock-dev libbenchmark-dev clang-format
  # Rendering of robot snapshots to PNG.
  libpng-dev
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
