#!/usr/bin/env bash
# The main job of `make sim`: the most end-to-end thing ramo does today. Until the host
# simulator exists (issue 10) it runs the kinematics of both shipped robots through the
# `ramo` CLI; each later capability adds its step here.
set -euo pipefail
BUILD=${1:-build/release}
RAMO="$BUILD/host-sim/ramo"
cd "$(dirname "$0")/.."
echo "== ramo fk: UR10e at a reach pose"
"$RAMO" fk --urdf config/robots/ur10e.urdf --base base_link --tip flange --q 0,-1.2,1.4,-1.8,-1.57,0
echo "== ramo fk: Panda at its ready pose"
"$RAMO" fk --urdf config/robots/panda.urdf --base panda_link0 --tip panda_link8 --q 0,-0.785,0,-2.356,0,1.571,0.785
