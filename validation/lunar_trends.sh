#!/usr/bin/env bash
# The paper's parameter studies of the lunar landing (Ji & Liang 2021, Sec. 5, Figs. 14-19 and
# 23-26) on the Eq. 6 bed, one GPU: the buffered lander on the soil calibrated against TJ-1
# (scenes/lunar_4-0_calibrated.yaml, mu_r = 0.5, elastic-plastic rolling), with one parameter
# changed per run:
#   V  landing speed 2, 3, 4, 5, 6 m/s, each in the modes 4-0, 2-2 and 1-2-1 (5 deg)   Figs. 14-16, 26
#   M  lander mass 600, 800, 1000, 1200, 1400 kg, 4-0 at 4 m/s                          Figs. 17-19
#   S  slope 2.5, 5, 7.5, 10 deg, modes 2-2 and 1-2-1 at 4 m/s                          Figs. 23-24
#   F  soil friction 0.2, 0.3, 0.44, 0.6, each mode at 4 m/s                            Fig. 25
# The bed is the one cuda/scripts/paper_scene.sh makes (beds/lunar_eq6.h5, deposited at mu = 0.44,
# mu_r = 0); the friction rows change the soil's friction for the landing only, as the paper's
# parameter does. Each run lasts 0.8 s (the paper's landings are over by about 0.6 s). The
# scenes are written beside the original (scenes/trend_*.yaml) so the relative bed path holds.
#   BUILD=build/dev OUT=/tmp/trends bash validation/lunar_trends.sh [CASE_REGEX]
# MAX_OVERLAP=0.5 adds `safety: {max_overlap_fraction: 0.5}` to every scene (the default guard,
# 0.25 of the smaller radius, stops the hardest landings when two soft spheres are pinched under a
# pad; the guard is a check, not a force, so a run that completes under both is the same run).
# SEED=2 makes and uses a second bed (beds/lunar_eq6_seed2.h5, the same spec with --seed 2) and
# names its cases with the suffix _seed2: the scatter between beds.
# then python3 validation/lunar_trends.py $OUT   (the table, the paper's claims checked, the chart)
set -u
OUT=${OUT:-$PWD/trend_out}
BUILD=${BUILD:-build/dev}
JOBS=${JOBS:-2}          # concurrent landings: the host-side multibody work overlaps the GPU's
ONLY=${1:-}
BASE=scenes/lunar_4-0_calibrated.yaml
SEED=${SEED:-}
MAX_OVERLAP=${MAX_OVERLAP:-}
BED=lunar_eq6${SEED:+_seed$SEED}
mkdir -p "$OUT" beds
log() { echo "== $* ($(date +%T))" | tee -a "$OUT/trends.txt"; }

if [[ ! -f beds/$BED.h5 ]]; then
  log "bed $BED (Eq. 6, CUDA backend)"
  "$BUILD/reference_cpu/regolith/touchdown_make_bed" --lander-mass 1000 --landing-speed 4 \
    --gravity 1.63 --footprint 4.85 --radius 0.0405 0.0495 --backend cuda --out beds \
    --name $BED --tolerance 5e-6 ${SEED:+--seed $SEED} >>"$OUT/trends.txt" 2>&1 || { log "bed failed"; exit 3; }
fi

# make_scene NAME MODE SLOPE SPEED MASS FRICTION: scenes/trend_NAME.yaml from the base scene
make_scene() {
  local name=$1 mode=$2 slope=$3 speed=$4 mass=$5 friction=$6
  sed -E -e "s/^(  mass: *)[0-9.eE+-]+/\1${mass}/" \
    -e "s/^(  landing_speed: *)[0-9.eE+-]+/\1${speed}/" \
    -e "s/^(  slope_angle: *)[0-9.eE+-]+/\1${slope}/" \
    -e "s/^(  landing_mode: *)[0-9-]+/\1${mode}/" \
    -e "0,/^    friction: *0\.44/s//    friction: ${friction}/" \
    -e "s/^(  end: *)[0-9.eE+-]+/\10.8/" \
    -e "s/^(  frame_interval: *)[0-9.eE+-]+/\10.4/" \
    -e "s#^(      file: \.\./beds/)lunar_eq6\.h5#\1${BED}.h5#" \
    "$BASE" >"scenes/trend_${name}.yaml"
  [[ -z $MAX_OVERLAP ]] || printf 'safety:\n  max_overlap_fraction: %s\n' "$MAX_OVERLAP" >>"scenes/trend_${name}.yaml"
  # every substitution must have happened: a silent miss would run the base case under a new name
  grep -q "^  mass: ${mass}\$" "scenes/trend_${name}.yaml" &&
    grep -q "^  landing_speed: ${speed}" "scenes/trend_${name}.yaml" &&
    grep -q "^  slope_angle: ${slope}" "scenes/trend_${name}.yaml" &&
    grep -q "^  landing_mode: ${mode}" "scenes/trend_${name}.yaml" &&
    grep -q "^    friction: ${friction}\$" "scenes/trend_${name}.yaml" &&
    grep -q "beds/${BED}.h5" "scenes/trend_${name}.yaml" ||
    { echo "lunar_trends.sh: the scene trend_${name} was not made as asked" >&2; return 1; }
}

# cases: NAME MODE SLOPE SPEED MASS FRICTION
cases() {
  for v in 2 3 4 5 6; do
    echo "V_40_v$v 4-0 0 $v 1000 0.44"
    echo "V_22_v$v 2-2 5 $v 1000 0.44"
    echo "V_121_v$v 1-2-1 5 $v 1000 0.44"
  done
  for m in 600 800 1200 1400; do echo "M_40_m$m 4-0 0 4 $m 0.44"; done
  for s in 2.5 7.5 10; do
    echo "S_22_s$s 2-2 $s 4 1000 0.44"
    echo "S_121_s$s 1-2-1 $s 4 1000 0.44"
  done
  for f in 0.2 0.3 0.6; do
    echo "F_40_f$f 4-0 0 4 1000 $f"
    echo "F_22_f$f 2-2 5 4 1000 $f"
    echo "F_121_f$f 1-2-1 5 4 1000 $f"
  done
}

run_case() {
  local name=$1${SEED:+_seed$SEED}
  shift
  make_scene "$name" "$@" || return 1
  local dir=/tmp/touchdown_trends/$name
  mkdir -p "$dir"
  local start=$(date +%s%N)
  "$BUILD/apps/touchdown" run "scenes/trend_${name}.yaml" --backend cuda --out "$dir" >"$OUT/run_${name}.txt" 2>&1
  local rc=$?
  echo "$name rc=$rc wall $(( ($(date +%s%N) - start) / 1000000 )) ms" | tee -a "$OUT/trends.txt"
  cp "$dir/trend_${name}_ledger.csv" "$OUT/" 2>/dev/null
  rm -rf "$dir"
}
export -f make_scene run_case
export BASE BUILD OUT BED SEED MAX_OVERLAP

log "landings (prefix '${ONLY}', ${JOBS} at a time)"
cases | grep -E "^${ONLY}" | xargs -P "$JOBS" -L 1 bash -c 'run_case "$@"' _
log "done"
