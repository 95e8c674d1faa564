#!/usr/bin/env bash
# scripts/callgrind-bench.sh [SESSION_DIR] [--cycles N] [--out DIR] [--exact]
#
# Instruction counts of the firmware cycle under valgrind's callgrind (issue 11,
# docs/bench.md): `ramo bench --callgrind` replays the session (default: the 50 000-point
# scenario B session of `ramo bench`, recorded natively first when missing) with the per-part
# clock off, and callgrind collects only inside the replayed cycles:
#   - with valgrind/callgrind.h at build time: CALLGRIND_TOGGLE_COLLECT around each
#     SessionReplay::cycle() (Application::runCycle: cycle() plus the executor's bookkeeping);
#     Repeatable to a few hundred instructions per run (the executor's two clock_gettime
#     calls: the vDSO's retry loop);
#   - --exact, or without callgrind.h (nothing collected): `ramo bench --no-clock` with
#     --toggle-collect on Application<SuctionDims>::cycle: exactly cycle(), the same count
#     every run.
# Prints instructions per cycle in total and per component (inclusive counts of the functions
# that make up each part; "inlined" when the compiler left no such function). Instruction
# counts are repeatable from run to run, unlike wall time.
#
# Environment: RAMO (the ramo binary, default build/release/host-sim/ramo).
set -euo pipefail

cd "$(dirname "$0")/.."
RAMO=${RAMO:-build/release/host-sim/ramo}
OUT=out/bench
SESSION=""
CYCLES=""
EXACT=0
while [ $# -gt 0 ]; do
  case "$1" in
    --cycles) CYCLES=$2; shift 2 ;;
    --out) OUT=$2; shift 2 ;;
    --exact) EXACT=1; shift ;;
    -h|--help) sed -n '2,22p' "$0"; exit 0 ;;
    -*) echo "callgrind-bench.sh: unknown option $1" >&2; exit 2 ;;
    *) SESSION=$1; shift ;;
  esac
done
command -v valgrind >/dev/null || { echo "callgrind-bench.sh: valgrind is not installed (apt-get install valgrind)" >&2; exit 2; }
command -v callgrind_annotate >/dev/null || { echo "callgrind-bench.sh: callgrind_annotate missing (package valgrind)" >&2; exit 2; }
[ -x "$RAMO" ] || { echo "callgrind-bench.sh: $RAMO not built (cmake --build build/release --target ramo)" >&2; exit 2; }
mkdir -p "$OUT"
if [ -z "$SESSION" ]; then
  SESSION=$OUT/session_B_suction_bin_50k
  if [ ! -f "$SESSION/session.yaml" ]; then
    echo "recording the default session natively (ramo bench) ..."
    "$RAMO" bench --cycles 1 --no-rt --json --out "$OUT" >/dev/null
  fi
fi
[ -f "$SESSION/session.yaml" ] || { echo "callgrind-bench.sh: $SESSION is not a session directory" >&2; exit 2; }

CG=$OUT/callgrind.out
JSON=$OUT/callgrind_bench.json
ARGS=()
args() {  # args MODE-FLAG
  ARGS=(bench "$SESSION" "$1" --no-rt --json --out "$OUT")
  [ -n "$CYCLES" ] && ARGS+=(--cycles "$CYCLES")
  return 0
}

run() {  # run [extra valgrind options]
  rm -f "$CG"
  valgrind --tool=callgrind --collect-atstart=no --callgrind-out-file="$CG" "$@" "$RAMO" "${ARGS[@]}" >"$JSON" 2>"$OUT/callgrind.log" || {
    echo "callgrind-bench.sh: the run failed; see $OUT/callgrind.log" >&2; tail -5 "$OUT/callgrind.log" >&2; exit 1; }
}
total_ir() {  # no early exit in awk: a SIGPIPE would fail the pipeline (pipefail)
  callgrind_annotate "$CG" 2>/dev/null | awk '/PROGRAM TOTALS/ && !done { gsub(",", "", $1); print $1; done = 1 }'
}

t0=$(date +%s)
IR=""
if [ $EXACT = 0 ]; then
  args --callgrind
  run
  MODE="CALLGRIND_TOGGLE_COLLECT around SessionReplay::cycle()"
  IR=$(total_ir)
fi
if [ -z "$IR" ] || [ "$IR" = "0" ]; then
  args --no-clock
  run "--toggle-collect=ramo::firmware::Application<ramo::SuctionDims>::cycle(long, long)"
  MODE="--toggle-collect on Application<SuctionDims>::cycle"
  IR=$(total_ir)
fi
t1=$(date +%s)
N=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["cycles"])' "$JSON")
[ -n "$IR" ] && [ "$N" -gt 0 ] || { echo "callgrind-bench.sh: nothing collected" >&2; exit 1; }

echo "callgrind: $SESSION, $N cycles ($MODE), $((t1 - t0)) s under valgrind"
printf "  %-12s %14s %12s\n" part "Ir total" "Ir / cycle"
printf "  %-12s %14s %12.0f\n" total "$IR" "$(awk -v a="$IR" -v b="$N" 'BEGIN { print a / b }')"

# Inclusive counts per function, then per component (the functions that make up each part).
callgrind_annotate --inclusive=yes --threshold=100 "$CG" 2>/dev/null >"$OUT/callgrind_inclusive.txt"
part() {  # part NAME REGEX...: the sum of the inclusive Ir of the matching functions
  local name=$1; shift
  local sum=0 found=0
  for re in "$@"; do
    local v
    v=$(awk -v re="$re" '$0 ~ re { gsub(",", "", $1); print $1; exit }' "$OUT/callgrind_inclusive.txt")
    if [ -n "$v" ]; then sum=$((sum + v)); found=1; fi
  done
  if [ $found = 1 ]; then
    printf "  %-12s %14d %12.0f\n" "$name" "$sum" "$(awk -v a="$sum" -v b="$N" 'BEGIN { print a / b }')"
  else
    printf "  %-12s %14s %12s\n" "$name" inlined -
  fi
}
part decode 'CandumpReplayBus::advanceTo' 'CandumpReplayBus::receive' 'Cia402BusMaster::dispatch' 'Cia402BusMaster::update' 'SkinDecoder::onFrame'
part controller 'Controller<ramo::SuctionDims>::step\('
part kinematics 'forwardKinematics<6>'
part manifold 'manifold::goalPose<' 'manifold::manifoldRows<'
part trajectory 'evaluateTrajectoryWorld'
part distances 'collectToolHull' 'collectTrajectoryHull'
part qp_solve 'QpSolver<[0-9]+, [0-9]+>::solve\('
part encode 'Cia402BusMaster::encode' 'Cia402BusMaster::send'
echo "  (per-part rows: inclusive Ir of the functions named in this script; full list: $OUT/callgrind_inclusive.txt)"
echo "  callgrind_annotate $CG  for the whole profile"
