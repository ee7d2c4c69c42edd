#!/usr/bin/env bash
# Installs every Debian package robocop builds, tests or runs with.
# Idempotent: packages already present are skipped; nothing is downloaded
# except through apt. Uses sudo when not run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libopencv-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libyaml-cpp-dev nlohmann-json3-dev
  gcc-avr avr-libc binutils-avr simavr libsimavr-dev libelf-dev avrdude
  clang libclang-rt-14-dev
  socat xvfb xdotool imagemagick universal-ctags
  chromium fonts-dejavu-core
  slurmctld slurmd slurm-client munge parallel
)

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

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
