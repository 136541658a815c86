#!/usr/bin/env bash
# Installs the Debian packages the project needs (idempotent: only what is missing).
set -euo pipefail

packages=(
  # build
  cmake ninja-build g++ pkg-config clang-format
  # a faster linker (cmake/Linker.cmake uses it when it is there)
  mold
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev valgrind
  # cross-checks against independent tools, and fuzzing
  libfuzzylite-dev fuzzylite octave octave-fuzzy-logic-toolkit octave-control clang libclang-rt-14-dev
  # Cortex-M4F and Cortex-M0 cross builds and their emulator
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  # RV32IMC (ESP32-C3 class) cross build and its emulator, for the fixed-point measurement
  # (qemu-system-misc holds qemu-system-riscv32; the Cortex-M0 one uses qemu-system-arm)
  gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf qemu-system-misc
  # simulator and the bicopter program
  libtomlplusplus-dev libeigen3-dev nlohmann-json3-dev libcli11-dev gnuplot-nox jq
  # the tuner (bicopter tune)
  libnlopt-cxx-dev
  # the report's HTML check (headless rendering); the station's tests drive it too
  chromium
  # bicopter station: the web server
  libcpp-httplib-dev
)
# The station's page fetches uPlot from the npm registry at build time (web/package-lock.json).
# Debian's nodejs and npm, unless a Node.js with its own npm is already installed.
if ! command -v npm >/dev/null 2>&1; then packages+=(nodejs npm); fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
