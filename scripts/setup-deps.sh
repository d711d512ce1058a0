#!/usr/bin/env bash
# Installs the Debian 12 packages mixsim builds, tests and renders with, only if
# they are missing. Idempotent and non-interactive; as a non-root user it prints
# the install command for the missing packages and exits 1.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  # toolchain
  build-essential cmake pkg-config git
  # libraries the simulator and controllers link
  libeigen3-dev coinor-libipopt-dev libyaml-cpp-dev libcli11-dev libnlopt-cxx-dev
  # run files (JSON)
  nlohmann-json3-dev
  # fuzz targets (issue 12): clang 14 with libFuzzer and the sanitizer runtimes
  clang-14 libclang-rt-14-dev llvm-14
  # tests and benchmarks
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  # physics plant
  libbullet-dev
  # off-screen rendering and video
  libosmesa6-dev libavcodec-dev libavformat-dev libavutil-dev libswscale-dev libstb-dev
  fonts-dejavu-core
  # plots and checking videos (ffprobe)
  gnuplot-nox ffmpeg
  # the cpu stage of scripts/test.sh runs the golden tests on an emulated CPU (scripts/cpu_check.sh)
  qemu-user
  # sweeps on Slurm (issue 13): the tests start a throw-away one-node cluster (tests/sweep/)
  slurmctld slurmd slurm-client munge
)

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  if [[ "$status" != "install ok installed" ]]; then
    missing+=("$pkg")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup-deps: missing ${#missing[@]} of ${#packages[@]} packages: ${missing[*]}"
if [[ $(id -u) -ne 0 ]]; then
  echo "setup-deps: not root; install them with:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi

export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup-deps: installed ${missing[*]}"
