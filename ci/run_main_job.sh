#!/usr/bin/env bash
# The main job (README quick start, called by ci/quickstart.sh): the quick lunar landing. Stage 1
# settles a bed of about 43,000 spheres of the paper's soil under lunar gravity
# (scenes/lunar_quick_bed.yaml); stage 2 lands the buffered 1000 kg lander on it at 4 m/s
# (scenes/lunar_quick.yaml, the paper's 4-0 mode on a small unbonded bed); then the plots.
# Output: runs/. A few minutes on one core (docs/landing.md).
# TOUCHDOWN_MAIN_JOB=demo runs the older ball-drop demo (scenes/demo_settle.yaml, demo_drop.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
touchdown=${TOUCHDOWN:-build/release/apps/touchdown}
if [ ! -x "$touchdown" ]; then
  echo "ci/run_main_job.sh: $touchdown is not built (run: cmake --preset release && cmake --build --preset release)" >&2
  exit 1
fi
job=${TOUCHDOWN_MAIN_JOB:-lunar_quick}
if [ "$job" = demo ]; then
  stage1=demo_settle stage2=demo_drop
else
  stage1=lunar_quick_bed stage2=lunar_quick
fi

# Stage 1 is reused when an earlier run of exactly this scene file completed.
settle_h5=runs/$stage1/$stage1.h5
if python3 - "$settle_h5" "scenes/$stage1.yaml" <<'PY' 2>/dev/null; then
import sys
from touchdown import read_metadata
meta = read_metadata(sys.argv[1])
same = meta.status == "completed" and meta.scene_text == open(sys.argv[2]).read()
sys.exit(0 if same else 1)
PY
  echo "== stage 1: reusing the settled bed in $settle_h5 (same scene, completed)"
else
  echo "== stage 1: settling the bed (scenes/$stage1.yaml)"
  "$touchdown" run "scenes/$stage1.yaml" --out "runs/$stage1"
fi

echo "== stage 2: scenes/$stage2.yaml"
"$touchdown" run "scenes/$stage2.yaml" --out "runs/$stage2"

echo "== plots"
python3 -m touchdown.plot "runs/$stage2/$stage2.h5" -o "runs/$stage2/plots"
python3 -m touchdown.plot "$settle_h5" -o "runs/$stage1/plots" > /dev/null

if [ "$job" = demo ]; then
  cat <<EOM

The demo is done. Where to look:
  runs/demo_drop/demo_drop.xdmf       open in ParaView (particle frames as a time series)
  runs/demo_drop/demo_drop.h5         frames, time histories and metadata (HDF5)
  runs/demo_drop/plots/*.png          energies, contacts, the ball's depth and the wall forces
EOM
else
  cat <<EOM

The quick lunar landing is done. Where to look:
  runs/lunar_quick/lunar_quick.xdmf          open in ParaView (File > Open, Apply; the soil
                                             frames are a time series: press Play; Point
                                             Gaussian representation, scale by 'radius')
  runs/lunar_quick/lunar_quick_landing.csv   per-leg and total force, each leg's buffer force
                                             and force on the cabin, cabin velocity, impact
                                             depth, footpad penetration, buffer strokes and
                                             energies, the ledger terms, per time step row
  runs/lunar_quick/lunar_quick_ledger.csv    peaks, and the energy ledger E0..E4, E4/E0 with
                                             the soil-side measurement and the closure error
  runs/lunar_quick/plots/landing_*.png       forces (the paper's Fig. 12), kinematics, the
                                             ledger; energies.png, contacts.png: the soil
  runs/lunar_quick/lunar_quick.h5            soil frames, time histories and metadata (HDF5)
Read it in Python: from touchdown.landing import Landing
  Landing("runs/lunar_quick/lunar_quick_landing.h5").ledger
What this run is and is not (a small unbonded bed, not the paper's): docs/landing.md
EOM
fi
