#!/usr/bin/env bash
# Installs every Debian package ramo needs that is not yet installed.
# Usage: scripts/install-deps.sh [--cross]   (--cross adds the aarch64 cross toolchain,
# qemu-user and the :arm64 -dev packages the cross build links against)
# Nothing is downloaded from anywhere but the configured Debian archive (the report page's
# three.js / uPlot / esbuild / playwright-core come from the npm registry at build time,
# pinned by host-sim/report/package-lock.json).
set -euo pipefail

host_pkgs=(
  build-essential cmake ninja-build ccache pkg-config
  libeigen3-dev libccd-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  liburdfdom-dev libtinyxml2-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  liborocos-kdl-dev libnanoflann-dev
  can-utils python3 python3-can clang libclang-rt-14-dev
  chromium zlib1g-dev valgrind
)
cross_pkgs=(
  g++-aarch64-linux-gnu qemu-user
  libc6-dev:arm64 libstdc++-12-dev:arm64 libccd-dev:arm64 libgtest-dev:arm64 libgmock-dev:arm64
  liburdfdom-dev:arm64 libtinyxml2-dev:arm64 libconsole-bridge-dev:arm64 libyaml-cpp0.7:arm64 zlib1g-dev:arm64
)

want=("${host_pkgs[@]}")
cross=0
for a in "$@"; do
  case "$a" in
    --cross) cross=1 ;;
    *) echo "install-deps.sh: unknown argument '$a' (expected --cross)" >&2; exit 2 ;;
  esac
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

if [ "$cross" -eq 1 ]; then
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    $SUDO dpkg --add-architecture arm64
    updated=0
  fi
  want+=("${cross_pkgs[@]}")
fi

# Node.js and npm: the machine's own (NodeSource 20 on the cabinet-build image) when there
# is one; Debian's would replace it with 18, too old for playwright-core.
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  want+=(nodejs npm)
fi

missing=()
for p in "${want[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#want[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
