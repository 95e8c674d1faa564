#!/usr/bin/env bash
# The main job of `make sim`: use case B of the paper on the host simulator — the suction
# cup picks a sphere from a tall cluttered bin seen as a point cloud while a hand
# approaches the forearm skin (config/scenarios/B_suction_bin.yaml). The firmware
# application runs against simulated CiA 402 drives; the run writes signals.csv, bus.log,
# metrics.json and a self-contained report.html. Before it, the same use case through the
# smaller `ramo` commands: kinematics, learning the approach from the demonstrations, the
# allowable manifold, the point cloud and a recorded enable sequence decoded.
set -euo pipefail
BUILD=${1:-build/release}
cd "$(dirname "$0")/.."
RAMO="$BUILD/host-sim/ramo"
OUT=${RAMO_OUT:-out/main-job}
mkdir -p "$OUT"
echo "== ramo fk: UR10e at a reach pose"
"$RAMO" fk --urdf config/robots/ur10e.urdf --base base_link --tip flange --q 0,-1.2,1.4,-1.8,-1.57,0
echo "== ramo learn: the vertical bin entry of use case B (5 demonstrations)"
"$RAMO" learn config/demos/bin/*.csv -o "$OUT/bin.yaml" --samples 100 --latent 4
echo "== ramo manifold: 5 goal poses on the sphere of config/tasks/suction_sphere.yaml"
"$RAMO" manifold config/tasks/suction_sphere.yaml --samples 5
echo
echo "== ramo cloud: the bin as the perception pipeline delivers it"
"$RAMO" cloud config/clouds/bin_clutter.pcd --nearest 0.5,0.0,0.3
echo "== ramo replay: a recorded enable sequence of the 6 drives (first lines)"
"$RAMO" replay tests/data/enable_sequence.log --bus config/buses/ur10e_3bus.yaml --decode > "$OUT/replay.txt"
head -n 12 "$OUT/replay.txt"
echo "== ramo sim: scenario B (suction cup, cluttered bin, a hand at the skin)"
"$RAMO" sim config/scenarios/B_suction_bin.yaml --out "$OUT/B_suction_bin"
echo "== main job done: open $OUT/B_suction_bin/report.html (learned model: $OUT/bin.yaml)"
