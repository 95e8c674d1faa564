#!/usr/bin/env bash
# Installs every Debian package ramo needs that is not yet installed.
# Usage: scripts/install-deps.sh [--cross | --cross-only | --check-cross] [--dev] [--no-update]
#   (none)        the host packages of `make sim` and `make test`'s release and asan stages
#   --cross       also the aarch64 cross toolchain, qemu-user and the :arm64 -dev packages the
#                 cross build links against (the aarch64 stage of `make test`)
#   --cross-only  only those (`make test` runs this in the background during the release and
#                 asan stages, after the host packages; see the Makefile)
#   --dev         also clang + libclang-rt-14-dev (the `fuzz` preset) and valgrind
#                 (scripts/callgrind-bench.sh; `ramo bench --callgrind` uses valgrind/callgrind.h
#                 when it is there at build time): nothing `make test` builds or runs needs them
#   --check-cross exit 0 if installing the cross packages only adds packages (or there is
#                 nothing to install), 3 if it would upgrade or remove an installed one (e.g. a
#                 newer libc6 or gcc-12-base that an :arm64 package must match): `make test`
#                 then installs them in the foreground, so no package the build is using
#                 changes under it. Adds the arm64 architecture and updates the lists if needed.
#   --no-update   no apt-get update before installing (the lists were just updated)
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
  can-utils python3 python3-can
  chromium zlib1g-dev
)
dev_pkgs=(clang libclang-rt-14-dev valgrind)
cross_pkgs=(
  g++-aarch64-linux-gnu qemu-user
  libc6-dev:arm64 libstdc++-12-dev:arm64 libccd-dev:arm64 libgtest-dev:arm64 libgmock-dev:arm64
  liburdfdom-dev:arm64 libtinyxml2-dev:arm64 libconsole-bridge-dev:arm64 libyaml-cpp0.7:arm64 zlib1g-dev:arm64
)

host=1 cross=0 dev=0 check=0 update=1
for a in "$@"; do
  case "$a" in
    --cross) cross=1 ;;
    --cross-only) cross=1 host=0 ;;
    --dev) dev=1 ;;
    --check-cross) check=1 cross=1 host=0 ;;
    --no-update) update=0 ;;
    *) echo "install-deps.sh: unknown argument '$a' (expected --cross, --cross-only, --dev, --check-cross, --no-update)" >&2; exit 2 ;;
  esac
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

want=()
if [ "$host" -eq 1 ]; then
  want+=("${host_pkgs[@]}")
  # Node.js and npm: the machine's own (NodeSource 20 on the cabinet-build image) when there
  # is one; Debian's would replace it with 18, too old for playwright-core.
  if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
    want+=(nodejs npm)
  fi
fi
if [ "$dev" -eq 1 ]; then want+=("${dev_pkgs[@]}"); fi
new_arch=0
if [ "$cross" -eq 1 ]; then
  if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    $SUDO dpkg --add-architecture arm64
    new_arch=1
  fi
  want+=("${cross_pkgs[@]}")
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
# --no-update: the lists are fresh (make test's --check-cross, just before, updated them with
# the arm64 architecture added); not with an architecture added by this run.
if [ "$update" -eq 1 ] || [ "$new_arch" -eq 1 ]; then
  $SUDO apt-get update -qq
fi
if [ "$check" -eq 1 ]; then
  # apt-get -s prints "Inst pkg (new)" for a new package, "Inst pkg [old] (new)" for an
  # upgrade, "Remv pkg" for a removal.
  sim=$(apt-get install -s -y --no-install-recommends "${missing[@]}")
  if grep -Eq '^(Inst [^ ]+ \[|Remv )' <<< "$sim"; then
    echo "install-deps --check-cross: the cross packages would change installed ones:"
    grep -E '^(Inst [^ ]+ \[|Remv )' <<< "$sim" | sed 's/^/  /'
    exit 3
  fi
  echo "install-deps --check-cross: ${#missing[@]} cross packages to add, no installed package changes"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
