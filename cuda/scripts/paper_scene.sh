#!/usr/bin/env bash
# The paper's lunar scene on one GPU (issue 8 "Performance"): makes the Eq. 6 bed of
# scenes/lunar_4-0.yaml with the CUDA backend (about 184,000 spheres of R = 45 mm +-10 %), then
# lands the buffered lander on it for 1.0 s with `touchdown run --backend cuda` (soil on the GPU,
# footpads as its mesh walls, multibody lander on the host). Prints the wall time of each stage;
# the landing's series and ledger are copied to $OUT.
#   BUILD=build/dev cuda/scripts/paper_scene.sh [scene]   (default scenes/lunar_4-0.yaml)
#   MU_R=0.4 BUILD=build/dev cuda/scripts/paper_scene.sh scenes/lunar_4-0_calibrated.yaml
set -u
OUT=${OUT:-$PWD/device_out}
BUILD=${BUILD:-build/dev}
SCENE=${1:-scenes/lunar_4-0.yaml}
# A scene of the calibrated soil (a line tagged CALIBRATED_MU_R, e.g. scenes/lunar_4-0_calibrated.yaml)
# needs MU_R, the calibrated rolling friction: the script writes scenes/<stem>_mu<MU_R>.yaml with that
# line's value replaced (beside the original, so the relative bed path holds) and runs that copy.
if grep -q CALIBRATED_MU_R "$SCENE"; then
  if ! [[ ${MU_R:-} =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]]; then
    echo "paper_scene.sh: $SCENE is a calibrated-soil scene: give MU_R=<calibrated rolling friction, a number >= 0> (docs/validation.md, \"Session 5\")" >&2
    exit 6
  fi
  COPY="${SCENE%.yaml}_mu${MU_R}.yaml"
  sed -E "s/^( *rolling_friction: *)[0-9.eE+-]+( *# *CALIBRATED_MU_R).*$/\1${MU_R}\2 (set by paper_scene.sh from MU_R)/" "$SCENE" >"$COPY"
  grep -n CALIBRATED_MU_R "$COPY"
  SCENE=$COPY
fi
STEM=$(basename "$SCENE" .yaml)
RUN_DIR=${RUN_DIR:-/tmp/touchdown_paper_scene}
mkdir -p "$OUT" beds "$RUN_DIR"
log() { echo "== $* ($(date +%T))" | tee -a "$OUT/paper_scene.txt"; }

if [[ ! -f beds/lunar_eq6.h5 ]]; then
  log "bed (Eq. 6, CUDA backend)"
  start=$(date +%s%N)
  "$BUILD/reference_cpu/regolith/touchdown_make_bed" --lander-mass 1000 --landing-speed 4 \
    --gravity 1.63 --footprint 4.85 --radius 0.0405 0.0495 --backend cuda --out beds \
    --name lunar_eq6 --tolerance 5e-6 2>&1 | tee -a "$OUT/paper_scene.txt"
  echo "bed wall time: $(( ($(date +%s%N) - start) / 1000000 )) ms" | tee -a "$OUT/paper_scene.txt"
fi

log "landing $SCENE (--backend cuda)"
start=$(date +%s%N)
"$BUILD/apps/touchdown" run "$SCENE" --backend cuda --out "$RUN_DIR" 2>&1 |
  tr '\r' '\n' | grep -v '^ *[0-9.]* %' | tail -60 | tee -a "$OUT/paper_scene.txt"
rc=${PIPESTATUS[0]}
echo "landing rc=$rc wall time: $(( ($(date +%s%N) - start) / 1000000 )) ms" | tee -a "$OUT/paper_scene.txt"
cp "$RUN_DIR/${STEM}_landing.csv" "$RUN_DIR/${STEM}_ledger.csv" "$OUT/" 2>/dev/null
log "done"
