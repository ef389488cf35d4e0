#!/usr/bin/env bash
# Installs every Debian package hilbench needs to build and test. Idempotent and non-interactive.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libbox2d-dev libeigen3-dev libopencv-dev
  libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libsqlite3-dev sqlite3 libpng-dev zlib1g-dev libzstd-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  # third-party tools the tests check the bench against
  python3-can python3-serial python3-nmea2 socat tshark can-utils nodejs gpsd gpsd-clients
  # the STM32F4 firmware (firmware/targets/stm32f4) and its self-test under QEMU's netduinoplus2
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  # the fuzz targets (scripts/fuzz.sh): libFuzzer and the sanitizers' runtime are clang's
  clang libclang-rt-14-dev
  # the SocketCAN VM (scripts/vcan-vm): QEMU, a static busybox, xz for the kernel image
  qemu-system-x86 busybox-static xz-utils
)
# NodeSource's nodejs brings npm and conflicts with Debian's npm package: add it only if missing.
command -v npm >/dev/null 2>&1 || packages+=(npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
else
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  export DEBIAN_FRONTEND=noninteractive
  echo "setup: installing ${missing[*]}"
  $sudo apt-get update -q
  $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# npm packages of the external checks (candied, @mcap/core, fzstd), pinned by
# tests/external/package-lock.json; installed again when one is missing.
here=$(cd "$(dirname "$0")/.." && pwd)
if ! (for p in candied @mcap/core fzstd; do [ -d "$here/tests/external/node_modules/$p" ] || exit 1; done); then
  echo "setup: npm ci in tests/external"
  (cd "$here/tests/external" && npm ci --no-audit --no-fund --loglevel=error)
fi
