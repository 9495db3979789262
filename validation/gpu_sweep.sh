#!/usr/bin/env bash
# The Earth drop (docs/validation.md) on one GPU: the main R = 45 mm run, each candidate reading of
# the paper's bond stiffness (docs/validation.md, "Readings of the bond law"), the R = 60 / 35 mm
# sensitivity and a second deposition, with the soil on the CUDA backend (touchdown_earth_drop
# --backend cuda: deposition and landing on the GPU, the lander on the host); first, the session-4
# rows: the flexible lander, the Eq. 6 paper-size bed, both, their checks and the lunar trend check
# on its Eq. 6 bed (ONLY=s4_ runs only those); before them the session-5 rows: the soil calibrated
# against TJ-1 (unbonded, rolling resistance MU_R, rigid walls; ONLY=s5_ runs only those, and
# MU_R=<value> must be given: a s5 row stops the script without it).
#
#   validation/gpu_sweep.sh OUTDIR          (on the device: validation/gpu_sweep.sh "$OUT")
#   MU_R=0.4 ONLY=s5_ validation/gpu_sweep.sh "$OUT"    (the session-5 rows, calibrated mu_r 0.4)
#
# Builds build/validation-cuda (CUDA required, sm_90) unless its driver exists, then runs the list
# below in priority order; a run starts only while BUDGET_S (default 420 s, counted from the start
# of this script, the build included) leaves at least MIN_RUN_S (default 40 s) and is cut at the
# budget. Writes per run OUTDIR/NAME.{yaml,csv,log} and one row of OUTDIR/runs.csv (rc, wall time,
# the compared quantities), OUTDIR/table.md (analyse_drop.py's table of the runs that finished);
# OUTDIR/sweep.txt is the log. Afterwards, on any machine:
#   python3 validation/analyse_drop.py OUTDIR/r45_primary OUTDIR/r45_matched ...
#
# Cost estimate (before any GPU run of this driver): the CUDA coupled loop ran the 187,900-sphere
# lunar scene at 1.0 ms per step (validation_data/paper_scene_h100); these beds are 16-85 k
# spheres, so at most ~1-1.5 ms per step with this driver's per-step sampling: 2555 steps
# (R = 45 mm, 0.05 of the Rayleigh step, 0.15 s) ~ 4 s, 5110 steps (0.025) ~ 8 s; the GPU
# deposition of a bed ~ 3-6 s (the 187,900-sphere bed took 4.2 s). The 11 runs: ~1.5-2 min;
# the build: a few minutes. The budget guard keeps the call inside ~8 minutes either way.
set -u
OUTDIR=${1:?usage: validation/gpu_sweep.sh OUTDIR}
mkdir -p "$OUTDIR"
OUTDIR=$(cd "$OUTDIR" && pwd)
BUILD=${BUILD:-build/validation-cuda}
BUDGET_S=${BUDGET_S:-420}
MIN_RUN_S=${MIN_RUN_S:-40}
BEDS=${BEDS:-/tmp/touchdown_gpu_sweep_beds}
T0=$(date +%s)
mkdir -p "$BEDS"
log() { echo "== $* ($(date +%T), +$(( $(date +%s) - T0 )) s)" | tee -a "$OUTDIR/sweep.txt"; }

log "gpu_sweep: $(git rev-parse --short HEAD 2>/dev/null) $(git status --porcelain 2>/dev/null | wc -l) changed paths"
nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv 2>&1 | tee -a "$OUTDIR/sweep.txt"

D=$BUILD/validation/touchdown_earth_drop
# A driver built before the session-5 options (--rolling-friction; the session-4 ones with it) is
# stale: rebuild it (incrementally) then too, or when REBUILD=1.
if [[ ! -x $D || ${REBUILD:-0} == 1 ]] || ! "$D" --help 2>/dev/null | grep -q -- --pad-rolling-friction; then
  log "configure and build $BUILD (touchdown_earth_drop only)"
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTOUCHDOWN_ENABLE_CUDA=ON \
    -DTOUCHDOWN_REQUIRE_CUDA=ON -DCMAKE_CUDA_ARCHITECTURES=90 -DTOUCHDOWN_BUILD_TESTS=OFF \
    -DTOUCHDOWN_BUILD_BENCHMARKS=OFF >"$OUTDIR/configure.log" 2>&1 \
    || { tail -30 "$OUTDIR/configure.log" | tee -a "$OUTDIR/sweep.txt"; exit 1; }
  cmake --build "$BUILD" --target touchdown_earth_drop -j"$(nproc)" >"$OUTDIR/build.log" 2>&1 \
    || { grep -E "error|Error" "$OUTDIR/build.log" | head -40 | tee -a "$OUTDIR/sweep.txt"; exit 1; }
  log "built"
fi

# Common to every run: the report's main configuration (docs/validation.md, "Reproduce"); the
# bed's margin and depth and the landing's duration are set per group of rows by `geometry`.
# BACKEND, MARGIN, DEPTH, EQ6_MARGIN, EQ6_DEPTH, MOON_MARGIN, MOON_DEPTH, DURATION, THREADS and
# ONLY (a regular expression on the run names) exist to dry-run this script on a CPU (e.g.
# BACKEND=cpu MARGIN=0.1 DURATION=0.005 ONLY=r60) or to run a subset (ONLY=s4_: the
# session-4 rows); leave the sizes unset on the device. DURATION, when set, overrides every row's.
COMMON="--backend ${BACKEND:-cuda} --max-overlap 0.75 --level"
ONLY=${ONLY:-.}
# EXTRA: driver options added to every row, e.g. EXTRA=--no-strut-contacts (all rows footpads only,
# should the struts' capsule contacts fail on the device: S0a against S0b tells).
THREADS=${THREADS:-$(nproc)}  # host threads of the flexible rows' FEM structures (one per structure;
                              # results are bitwise independent of the count, coupling tests)
ROW_MARGIN= ROW_DEPTH= ROW_DURATION= ROW_BED=
geometry() {  # geometry MARGIN DEPTH DURATION BEDTAG: the bed and landing of the rows that follow
  ROW_MARGIN=$1 ROW_DEPTH=$2 ROW_DURATION=${DURATION:-$3} ROW_BED=$4
}
# Readings (docs/validation.md): bond modulus E_b and bond Poisson ratio nu_b, k_n = E_b/(r_i+r_j),
# k_n/k_s = 2 (1 + nu_b). The steps of the stiffer-shear and stiffer readings are halved
# (0.025 of the Rayleigh step): their bonded-pair frequency is 1.4-1.7 times the primary's
# (touchdown_bond_readings, "pair step / primary"), and 0.1 was already unstable for the primary.
LITERAL_EB=3.1045e5   # pi R^2 E at R = 45 mm: the printed pi E R_i R_j / (R_i + R_j) as Pa/m
MATCHED_EB=1.485e8    # bed M = continuum M (65.7 MPa): two steps of E_b x continuum / M on the 1941-sphere
                      # bed of touchdown_bond_readings --radius 0.045 --side 26.6 (porosity 0.430):
                      # 48.8 -> 140.8 MPa (M 0.948) -> 148.5 MPa (M 0.997); docs/validation.md
XI1_NU=-0.5           # k_s = k_n
MINDLIN_NU=-0.392857  # xi = (2 - nu) / (2 (1 - nu)) = 1.2143 at nu = 0.3

echo "name,reading,radius_m,seed,step_fraction,bond_modulus_Pa,bond_poisson_ratio,rc,wall_s,particles,bonds,steps,peak_leg_force_kN,mean_max_pad_penetration_mm,max_pad_penetration_mm,max_com_descent_mm,max_buffer_stroke_mm,broken_bonds,max_closure,final_cabin_vz,max_particle_overlap_ratio_sampled,fidelity,bed_side_m,bed_depth_m,max_ledger_closure,peak_structure_strain_J,strut_contacts,peak_total_strut_force_kN,soil,rolling_friction,landing_time_s,porosity" \
  >"$OUTDIR/runs.csv"
value() { grep -E "^$1:" "$2" 2>/dev/null | head -1 | cut -d: -f2- | tr -d ' []' | tr ',' ';'; }

run() {  # run NAME READING RADIUS SEED STEP_FRACTION SETTLE_TOLERANCE [extra driver options]
  local name=$1 reading=$2 radius=$3 seed=$4 fraction=$5 settle=$6; shift 6
  [[ $name =~ $ONLY ]] || return 0
  local elapsed=$(( $(date +%s) - T0 )) left
  left=$(( BUDGET_S - elapsed ))
  if (( left < MIN_RUN_S )); then
    log "skip $name: $left s of the budget left"
    echo "$name,$reading,$radius,$seed,$fraction,,,skipped,,,,,,,,,,,,,,,,,,,,,,,," >>"$OUTDIR/runs.csv"
    return
  fi
  log "run $name ($reading, R = $radius m, seed $seed, step $fraction; $left s left)"
  local start rc wall y=$OUTDIR/$name.yaml
  start=$(date +%s%N)
  timeout $(( left - 5 )) "$D" $COMMON --margin "$ROW_MARGIN" --depth "$ROW_DEPTH" --duration "$ROW_DURATION" \
    --radius "$radius" --seed "$seed" --step-fraction "$fraction" --settle-tolerance "$settle" \
    --bed-cache "$BEDS/bed${ROW_BED}_r${radius}_s${seed}_m${ROW_MARGIN}_d${ROW_DEPTH}.bin" \
    --csv "$OUTDIR/$name.csv" --summary "$y" "$@" ${EXTRA:-} >"$OUTDIR/$name.log" 2>&1
  rc=$?
  wall=$(awk "BEGIN{printf \"%.1f\", ($(date +%s%N) - $start) / 1e9}")
  echo "$name,$reading,$radius,$seed,$fraction,$(value bond_modulus_Pa "$y"),$(value bond_poisson_ratio "$y"),$rc,$wall,$(value particles "$y"),$(value bonds "$y"),$(value steps "$y"),$(value peak_leg_force_kN "$y"),$(value mean_max_pad_penetration_mm "$y"),$(value max_pad_penetration_mm "$y"),$(value max_com_descent_mm "$y"),$(value max_buffer_stroke_mm "$y"),$(value broken_bonds "$y"),$(value max_closure "$y"),$(value final_cabin_vz "$y"),$(value max_particle_overlap_ratio_sampled "$y"),$(value fidelity "$y"),$(value bed_side_m "$y"),$(value bed_depth_m "$y"),$(value max_ledger_closure "$y"),$(value peak_structure_strain_J "$y"),$(value strut_contacts "$y"),$(value peak_total_strut_force_kN "$y"),$(value soil "$y"),$(value rolling_friction "$y"),$(value landing_time_s "$y"),$(value porosity "$y")" \
    >>"$OUTDIR/runs.csv"
  grep -E "^summary:|^bed:|^soil:|^blow-up|^punch-through|^non-finite|^error|^invalid|unavailable" "$OUTDIR/$name.log" | tee -a "$OUTDIR/sweep.txt"
  log "$name rc=$rc wall $wall s$( ((rc == 4)) && echo ' (punch-through: a pad reached the floor; summary up to then)')"
  if (( rc == 5 )); then log "no usable CUDA device or a build without CUDA: stopping"; exit 5; fi
}

# Eq. 6 (paper; docs/validation.md "Domain"): D = alpha sqrt(M H / 1000), H = v^2 / (2 g) = 1.959 m,
# M = 3000 kg: D = 1.018-1.940 m for alpha = 0.42-0.8. The domain chosen: depth D and margin D
# beyond the pad rims (bed 8.729 x 8.729 x 1.940 m, ~222,000 spheres deposited), with alpha = 0.8:
# D is the shock's propagation distance, which the bed must contain down and sideways, alpha of
# this soil is unknown so the larger (conservative) end is taken, and it is the rule of the
# project's other Eq. 6 beds (scenes/earth_validation.yaml 8.729 x 1.940 m; the lunar
# scenes/lunar_4-0.yaml 8.395 x 1.772 m, 187,900 spheres, the paper's 190,200).
EQ6_MARGIN=${EQ6_MARGIN:-1.940} EQ6_DEPTH=${EQ6_DEPTH:-1.940}
MOON_MARGIN=${MOON_MARGIN:-1.772} MOON_DEPTH=${MOON_DEPTH:-1.772}  # D for 1000 kg at 4 m/s, g = 1.63
MOON="--mass 1000 --speed 4 --gravity 1.63"
# --- Session 5 rows (docs/validation.md, "Session 5: the soil calibrated against TJ-1"), first in
# priority; run only them with ONLY=s5_. The soil: unbonded Table 1 spheres with rolling resistance
# mu_r = MU_R (constant directional torque) from the triaxial calibration against TJ-1's 47.6 deg
# (docs/verification/soil_calibration.md), on the sphere-sphere and sphere-wall pairs; the
# lander-soil pair keeps Table 3's mu_s = 0.3, e_s = 0.1 and no rolling resistance; the beds are
# deposited without rolling resistance (the same bed caches as the bonded rows: the same particle
# positions) and mu_r is switched on for the landing; rigid floor and sides (the absorbing planes'
# wave speeds come from the bonds). MU_R has no default: a s5 row stops the script without it.
# The law is the constant directional torque (the driver's --rolling-model default): MU_R must
# come from a calibration with that law. The CUDA backend also runs --rolling-model elastic_plastic
# (the calibrated soil, mu_r = 0.5; since baf3bb1), which these rows do not pass.
# Each comment: what the row tests, its estimated H100 wall time, and the PREDICTION written before
# any run (the reasons in docs/validation.md). Wall times from the measured s4 rows: a row is the
# bed's GPU deposition (~4 s at 220 k spheres, first row of a bed only) + ~6 s of host set-up and
# sampling + 0.64 ms per landing step at 220 k spheres (S2 and S7 solved for these), the flexible
# level +2.2 ms per step (S3 against S2); 0.4 s of drop = 6815 steps at 0.05 of Rayleigh.
# The eight rows: ~135 s, ~270 s at twice that, inside the 420 s budget on an existing build.
S5_SOIL="--no-bonds --rigid-walls"
run5() {  # run5 NAME ...: a session-5 row (as run), refused without MU_R
  [[ $1 =~ $ONLY ]] || return 0
  (( BUDGET_S - ($(date +%s) - T0) < MIN_RUN_S )) && { run "$@"; return; }   # skipped by the budget
  if [[ -z ${MU_R:-} ]]; then
    log "stop: row $1 needs MU_R, the calibrated rolling friction (docs/verification/soil_calibration.md): e.g. MU_R=0.4 ONLY=s5_ $0 OUTDIR"
    exit 6
  fi
  if ! [[ $MU_R =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]]; then
    log "stop: MU_R='$MU_R' is not a number >= 0"
    exit 6
  fi
  run "$@"
}
# --- Session 10 rows (docs/validation.md, "Session 10"); run only them with ONLY=s10_. The s9
# rows' soil and lander at the oedometric calibration's final grain E, 4.5e9 Pa (E x 92; the s9
# rows ran at 5.3e9, the top of its 3.9-5.3e9 range), on four beds (the s9 rows had two), and on
# bed 1 the checks the s9 rows did not have: the paper's own 100 + 100 mm stage split, half the
# step; on bed 4 the spring-dashpot faces and the flexible level. Each E has its own bed caches
# (_d20r_E4.5e9). Cost (H100, from V1/V2): a new bed ~100 s (deposition ~50 s, landing ~45 s), a
# row on a cached bed ~45 s, half the step ~90 s, the flexible level ~+60 s.
# PREDICTIONS (written 2026-12-14 before any run at 4.5e9), interpolated in log E between the means
# of E x 10 (83.6 kN, 130 mm) and E x 109 (115.4 kN, 94.4 mm): ~30 kN and -34 mm per decade of E,
# so at 4.5e9 (-0.07 decade) ~113 kN and ~97 mm, each bed within the +-13 % scatter of the s8
# beds: 5 ms force 100-125 kN, pad penetration 85-110 mm; c_p from the contacts ~178 m/s (M ~
# E^0.59, c_p ~ E^0.3); the 4-bed mean misses the force goal (> 88 kN) and meets the immersion
# goal (81-99 mm) if the scatter allows.
S10_E=4.5e9
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.15 "_d20r_E${S10_E}"
S10_SOIL="--no-bonds --grain dimer --member-spacing 2 --placement random --youngs-modulus $S10_E \
  --rolling-friction 1.5 --rolling-model elastic_plastic"
S10_TJ1="$S10_SOIL --stage1-stroke 0.2"
run s10_E45_seed1        tj1_angle 0.045 1 0.05 1e-5 $S10_TJ1
# Outcome of the s10 rows (H100, 2026-12-14; written after the runs, docs/validation.md "Session
# 10"): c_p 177.5-177.8 m/s; beds 1-4 at 5 ms 231.5 / 103.1 / 122.2 / 89.4 kN (three beds put one
# buffer hard into its stop; 89.4-109.1 kN outside the stop impacts), penetration 74.3 / 96.1 /
# 79.0 / 87.6 mm (mean 84.3): beds 1 and 3 shallower and bed 1's force far above the predicted
# ranges; half the step, the spring-dashpot faces and the flexible level as predicted; the split
# rows 154.8 / 138.5 / 156.9 / 141.0 kN, 90 kN axial, 76.2 / 98.8 / 80.0 / 82.0 mm.
# W5: the paper's own split (100 + 100 mm, physics.md's assumption) at the matched E: the paper's
# simulation with the soil's modulus. PREDICTION: the first stage is used up on every leg and the
# 90 kN second stage crushes (as in the paper's own simulation: 94 kN, 88 mm, "the two-stage buffer
# devices play a role"); buffer axial peak >= 90 kN on every leg (well above at a leg reaching
# 200 mm), strokes 110-170 mm, pad 5 ms force 110-135 kN (the stiffer stage passes more force),
# pad penetration 95-115 mm (more force on the pads, deeper than W1).
run s10_E45_seed1_s100   tj1_angle 0.045 1 0.05 1e-5 $S10_SOIL --stage1-stroke 0.1
# W6: half the step. PREDICTION: within 4 % of W1 in the 5 ms force and 1 % in the penetration, as
# on every earlier row family (the s7 and s8 rows).
run s10_E45_seed1_dt025  tj1_angle 0.045 1 0.025 1e-5 $S10_TJ1
run s10_E45_seed2        tj1_angle 0.045 2 0.05 1e-5 $S10_TJ1
run s10_E45_seed2_s100   tj1_angle 0.045 2 0.05 1e-5 $S10_SOIL --stage1-stroke 0.1
run s10_E45_seed3        tj1_angle 0.045 3 0.05 1e-5 $S10_TJ1
run s10_E45_seed4        tj1_angle 0.045 4 0.05 1e-5 $S10_TJ1
# W7: spring-dashpot floor and sides (docs/theory/boundaries.md) on bed 4. PREDICTION: within 3 %
# of W4 in force and penetration: at 1.94 m the faces' static spring (K_n = 4/3 G / R_b) adds little
# stiffness under the pads (on the 0.8 m CPU bed it took 30 mm off the dashpot face's sink).
run s10_E45_seed4_spring tj1_angle 0.045 4 0.05 1e-5 $S10_TJ1 --absorbing-model spring_dashpot
# W8: the flexible level on bed 4. PREDICTION: within 5 % of W4 (flexible against buffered was
# within 2 % on the s4 rows; the stiffer soil loads the structure faster, hence the wider bound).
run s10_E45_seed4_flex   tj1_angle 0.045 4 0.05 1e-5 $S10_TJ1 --fidelity flexible --threads "$THREADS"
# W9, W10: the paper's split on beds 4 and 3 (added after W5 and the bed-2 row, which crushed the
# second stage on every leg: buffer axial 90 kN, pad 5 ms 139-155 kN, 85.9 / 108.8 mm). PREDICTION
# (from those two): the same on both beds; pad 5 ms force 125-160 kN, penetration (mean of the
# legs) 70-105 mm, strokes 100-190 mm, no leg at the 200 mm stop.
run s10_E45_seed4_s100   tj1_angle 0.045 4 0.05 1e-5 $S10_SOIL --stage1-stroke 0.1
run s10_E45_seed3_s100   tj1_angle 0.045 3 0.05 1e-5 $S10_SOIL --stage1-stroke 0.1
# --- Session 9 rows (docs/validation.md, "Session 9"); run only them with ONLY=s9_. The TJ-1-angle
# soil of the s8 rows (2.0 dimers, elastic-plastic mu_r 1.5, random placement, 0.2 m first stage,
# absorbing floor and sides) with a grain E STIFF_E (default 1.22e10 Pa = 250 x Table 1's) instead
# of E x 10: Table 1's 48.8 MPa is the paper's elastic modulus of lunar soil, a property of the bed,
# and at E x 10 the bed's P-wave modulus from its contacts is rho c_p^2 = 750 x 86.6^2 = 5.6 MPa
# against the 65.7 MPa of a continuum of E = 48.8 MPa (the bonded bed's "matched" reading used the
# same target). A Hertz bed's modulus goes as E^(2/3), so ~E x 250 matches; the confined-compression
# calibration (docs/verification/soil_calibration.md, session 9) sets STIFF_E on the soil, not on
# the drop. Each E has its own bed cache. Cost (H100): the step 1/sqrt(25) of the s8 rows' (3.7e-6
# s): deposition ~5 x 22.6 s, landing ~40,400 steps at ~1 ms + 13 s, ~3 min a bed at E x 250.
# Update before the first stiff run: the confined-compression calibration (unload-reload modulus at
# 100 kPa, E x 10 and E x 100 on seed 1: 17.7 and 62.7 MPa, M ~ E^0.55 there) puts the match
# M(100 kPa) = 65.7 MPa at E = 5.3e9 Pa (E x 109; at 50 / 200 kPa it would be 1.5e10 / 2.7e9); the
# default follows it. At E x 109 the step is 1/3.3 of the s8 rows' (~2 min a bed: deposition ~75 s,
# 26,600 landing steps ~40 s + 13 s), the elastic part of the sink ~6 mm, c_p ~ 190 m/s; the
# predictions below hold as written for it.
# After the runs, the calibration's final pooled fit gave E = 4.5e9 Pa (range 3.9-5.3e9): the
# default stays at the 5.3e9 the rows ran with, so that it reproduces them; STIFF_E=4.5e9 is the
# calibrated centre.
STIFF_E=${STIFF_E:-5.3e9}
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.15 "_d20r_E${STIFF_E}"
TJ1_STIFF="--no-bonds --grain dimer --member-spacing 2 --placement random --youngs-modulus $STIFF_E \
  --rolling-friction 1.5 --rolling-model elastic_plastic --stage1-stroke 0.2"
# V1 (~3 min) U4 (80.2 kN at 5 ms, 106.0 mm; 4 beds 83.6 +- 4.3 kN, 130 +- 17 mm) at E x 250 on bed
# 1. PREDICTION (written before any stiff run): the elastic part of the sink (Boussinesq under a
# pad, ~30 mm at E x 10) falls ~E^(-2/3), ~4 mm; the plastic part is set by the angle, unchanged:
# pad penetration 70-100 mm (best 85), 5 ms force 82-100 kN (stiffer soil, the first stage at its
# plateau sooner), strokes 160-200 mm with more legs at the 200 mm stop, rebound slower (0.2-0.6
# m/s: less elastic energy in the bed); c_p from the contacts ~250 m/s (x 25^(1/3) = 2.9).
run s9_d20_eq6_ep15_stiff_abs        tj1_angle 0.045 1 0.05 1e-5 $TJ1_STIFF
# Outcome of V1 and V2 (H100, e20d1e2; written after the runs): 124.9 / 105.8 kN at 5 ms (raw 142.5 /
# 130.0), 88.7 / 100.0 mm, c_p 187 m/s, two buffers at the stop on bed 1; the penetration, strokes,
# rebound and c_p as predicted, the force above the predicted 82-100 kN on both beds.
run s9_d20_eq6_ep15_stiff_abs_seed2  tj1_angle 0.045 2 0.05 1e-5 $TJ1_STIFF
run s9_d20_eq6_ep15_stiff_abs_seed3  tj1_angle 0.045 3 0.05 1e-5 $TJ1_STIFF
# --- Session 8 rows (docs/validation.md, "Session 8"); run only them with ONLY=s8_. The soil at
# TJ-1's friction angle (docs/validation.md, "A soil at TJ-1's angle (E x 10)": 2.0 dimers,
# elastic-plastic mu_r 1.5, random placement, E = 488 MPa, ten times Table 1's; 0.2 m first stage;
# on the CPU's 0.8 m bed in a rigid box 101.9 / 90.4 kN and 97.1 / 108.3 mm) on the Eq. 6 bed,
# first in a rigid box as on the CPU, then with absorbing floor and sides (U4: since 7ec2df7 and
# 505597b the CUDA backend takes clumps with absorbing planes and the planes of an unbonded bed get
# their wave speeds from its contacts). PREDICTIONS written before any run:
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.15 "_d20r_E10"  # its own bed cache (grain, placement, E)
# U1 (~1-2 min: the deposition at the E x 10 step, 1.857e-5 s, is 3.2 times the paper-E steps)
# PREDICTION: 85-100 kN at 5 ms, 85-100 mm of pad penetration (the Table 1 bonded soil was 14 %
# shallower on the Eq. 6 bed than on the 0.8 m one, the sphere soils 4-10 %); strokes 150-190 mm,
# no hard stop; it rebounds as on the CPU bed. The deposition may stop at the overlap guard as the
# paper-E dimers did at t = 1.48 s (T10); at E x 10 the overlaps are about 4.6 times smaller.
TJ1_SOIL="--no-bonds --grain dimer --member-spacing 2 --placement random --youngs-modulus 4.88e8 \
  --rolling-friction 1.5 --rolling-model elastic_plastic --stage1-stroke 0.2"
TJ1="$TJ1_SOIL --rigid-walls"
run s8_d20_eq6_ep15_E10_random       tj1_angle 0.045 1 0.05 1e-5 $TJ1
# U2 (~1-2 min) U1 on a second bed (seed 2). PREDICTION: within the bed-to-bed scatter of the
# sphere rows (T1 against its seed 2: 5 ms force +23 %, penetration -3 %), so 75-115 kN, 85-105 mm.
run s8_d20_eq6_ep15_E10_random_seed2 tj1_angle 0.045 2 0.05 1e-5 $TJ1
# U3 (~1 min) U1 at R = 60 mm (the particle-size sensitivity). PREDICTION: the force within 10 % of
# U1, penetration -5 to +15 % (T13 against T9: +10 %).
run s8_d20_eq6_ep15_E10_random_r60   tj1_angle 0.060 1 0.05 1e-5 $TJ1
# U4 (~30 s, U1's bed) U1 with absorbing floor and sides. PREDICTION: within 5 % of U1 in force
# and penetration (the Table 1 rows: rigid against absorbing walls within the time-step scatter,
# the impact's 70 ms being long against the bed's wave transit); the rebound a little slower.
run s8_d20_eq6_ep15_E10_random_abs   tj1_angle 0.045 1 0.05 1e-5 $TJ1_SOIL
# U5-U7, U4's checks (written after U1-U4: U1 85.3 kN at 5 ms, 102.5 mm; seed 2 87.6 kN, 128.5 mm;
# R = 60 mm 100.8 kN, 110.3 mm; U4 80.2 kN, 106.0 mm). PREDICTIONS: U5 (seed 2 with absorbing
# planes) within the U1/U2 scatter: 78-92 kN, 105-135 mm; U6 (half the step) within 3 % of U4 (the
# CPU row: -0.2 % / +0.04 %); U7 (the flexible level) within 3 % of U4 in penetration (T11 against
# T9: +2 %).
run s8_d20_eq6_ep15_E10_random_abs_seed2    tj1_angle 0.045 2 0.05  1e-5 $TJ1_SOIL
run s8_d20_eq6_ep15_E10_random_abs_dt025    tj1_angle 0.045 1 0.025 1e-5 $TJ1_SOIL
run s8_d20_eq6_ep15_E10_random_abs_flexible tj1_angle 0.045 1 0.05  1e-5 $TJ1_SOIL --fidelity flexible --threads "$THREADS"
# U8, U9: U4 on beds 3 and 4, the scatter between beds (written after U5: 106.0 against 135.6 mm).
# PREDICTION: 80-88 kN at 5 ms, 100-140 mm.
run s8_d20_eq6_ep15_E10_random_abs_seed3    tj1_angle 0.045 3 0.05  1e-5 $TJ1_SOIL
run s8_d20_eq6_ep15_E10_random_abs_seed4    tj1_angle 0.045 4 0.05  1e-5 $TJ1_SOIL
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.25 "_random"
# U10, U11: T9 (the Table 1 bonded soil, column-free bed, 0.2 m stage: 84.0 kN, 105.8 mm) on beds 2
# and 3, the same scatter for the bonded soil. PREDICTION: 80-105 kN at 5 ms, 100-125 mm (the lattice
# T1 and its seed 2: 83.0 / 102.0 kN, 117.0 / 114.0 mm).
run s8_r45_eq6_s200_random_seed2    primary 0.045 2 0.05  1e-5 --stage1-stroke 0.2 --placement random
run s8_r45_eq6_s200_random_seed3    primary 0.045 3 0.05  1e-5 --stage1-stroke 0.2 --placement random
# --- Session 7 rows (docs/validation.md, "Session 7: the first stage the test needs"); run only
# them with ONLY=s7_. The test's report (80 kN at most on a leg, 90 mm, the 90 kN second stage
# idle) bounds the first stage's stroke: the 57.7 kJ of touchdown plus M g times the descent must
# go into the first stage (50 kN x s1 on each of four legs) and the soil (at most 4 x 80 kN x 90 mm
# = 28.8 kJ), so s1 >= ~0.16-0.18 m, against the 0.1 m that physics.md assumes (100 + 100 mm).
# These rows take the test's statement literally: the whole 0.2 m capacity is the first stage
# (--stage1-stroke 0.2; the second stage then has no stroke: a hard stop at 0.2 m). They are a
# reading of the test's report, not a fit to its numbers. PREDICTIONS written before any run:
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.25 ""
# T1 (~15 s) S2 (Table 1 bonded soil, primary reading, Eq. 6 bed; 128.3 kN, 143.4 mm with the
# second stage crushing) with the 0.2 m first stage. PREDICTION: peak leg force 75-95 kN (best 85:
# while the first stage crushed, the pads carried 46-80 kN on the 0.8 m bed, about +10 % on this
# bed), pad penetration 100-140 mm (best 120: the pads are pushed only to the first stage's level),
# strokes 130-190 mm, no hard stop, the bonded bed still throws the lander back.
run s7_r45_eq6_s200            primary 0.045 1 0.05  1e-5 --stage1-stroke 0.2
# T2 (~25 s) T1's step check. PREDICTION: within 3 % in penetration, 7 % in force (the bonded rows).
run s7_r45_eq6_s200_dt025      primary 0.045 1 0.025 1e-5 --stage1-stroke 0.2
# T3 (~15 s) T1 on the second deposition. PREDICTION: within 5 % / 8 % (S6 against S2).
run s7_r45_eq6_s200_seed2      primary 0.045 2 0.05  1e-5 --stage1-stroke 0.2
# T4 (~17 s) T1 at the flexible level. PREDICTION: within 3 % of T1 (S3 against S2: -0.2 / +0.8 %).
run s7_r45_eq6_s200_flexible   primary 0.045 1 0.05  1e-5 --stage1-stroke 0.2 --fidelity flexible --threads "$THREADS"
# T5 (~10 s) T1 at R = 60 mm. PREDICTION: force +0-20 %, penetration -15-0 % (the 0.8 m bonded pair).
run s7_r60_eq6_s200            primary 0.060 1 0.05  1e-5 --stage1-stroke 0.2
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.4 ""
# T6 (~15 s) the calibrated cohesive soil (docs/verification/soil_calibration.md 10.7: mu_r 0.5
# elastic-plastic, bonds 110 / 27.5 kPa; 65.5 kN, 367 mm on the 0.8 m CPU bed) on the Eq. 6 bed,
# the default 0.1 m first stage (its buffers stroke 11-57 mm, so s1 does not matter). PREDICTION:
# 60-68 kN, 330-380 mm (the unbonded soil moved -4 % / -5 % from the 0.8 m CPU bed to this one).
run s7_r45_eq6_mu05_b110       calibrated_bonded 0.045 1 0.05 1e-5 --rigid-walls --rolling-friction 0.5 \
  --rolling-model elastic_plastic --tensile-strength 110e3 --shear-strength 27.5e3 --gap-tolerance 0.02
# The column-free bed (the bed generator's --placement random, random sequential addition: the
# lattice's beds are stacks of near-vertical columns, docs/theory/bonds.md). PREDICTIONS:
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.4 "_random"  # its own bed cache (a cache names its placement)
# T7 (~20 s) the calibrated unbonded soil (mu_r 0.5; C0: 58.3 kN, 485 mm on the lattice bed) on it:
# 50-65 kN, 420-600 mm (its friction angle is set by mu_r and the density more than by the columns).
run s7_r45_eq6_mu05_random     calibrated 0.045 1 0.05 1e-5 --no-bonds --rigid-walls --rolling-friction 0.5 \
  --rolling-model elastic_plastic --placement random
# T8 (~15 s) mu_r 1.0 on it (the lattice beds jam at mu_r >= 0.7 in the triaxial test): either the
# overlap guard stops it, or 60-80 kN and 250-450 mm.
run s7_r45_eq6_mu10_random     calibrated 0.045 1 0.05 1e-5 --no-bonds --rigid-walls --rolling-friction 1.0 \
  --rolling-model elastic_plastic --placement random
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.25 "_random"
# T9 (~15 s) T1 on the column-free bed. PREDICTION: within 10 % of T1 in force, 0 to +25 % in
# penetration (bonded columns under the pads carry load stiffly).
run s7_r45_eq6_s200_random     primary 0.045 1 0.05  1e-5 --stage1-stroke 0.2 --placement random
# T11-T13, T9's checks (written after T9: 99.5 / 84.0 kN, 105.8 mm). PREDICTIONS: the flexible level
# within 3 % of T9 in penetration (T4 against T1: -0.7 %); half the step within 3 %; R = 60 mm
# -5 to -15 % in penetration (T5 against T1: -8 %).
run s7_r45_eq6_s200_random_flexible primary 0.045 1 0.05 1e-5 --stage1-stroke 0.2 --placement random --fidelity flexible --threads "$THREADS"
run s7_r45_eq6_s200_random_dt025    primary 0.045 1 0.025 1e-5 --stage1-stroke 0.2 --placement random
run s7_r60_eq6_s200_random          primary 0.060 1 0.05 1e-5 --stage1-stroke 0.2 --placement random
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.4 "_d20"
# T10 (~30 s) the 2.0 dimers at mu_r 0.5 (docs/validation.md, "Session 7: a clump soil on the drop":
# 68.7 kN, 314 mm on the 0.8 m CPU bed, absorbing walls) on the Eq. 6 bed; rigid walls (the CUDA
# backend refused clumps with absorbing planes until 7ec2df7). PREDICTION: 60-72 kN, 270-330 mm (the spheres'
# soils were 4-10 % shallower on this bed than on the 0.8 m one).
run s7_d20_eq6_mu05            clump_d20 0.045 1 0.05 1e-5 --no-bonds --rigid-walls --grain dimer --member-spacing 2.0 \
  --rolling-friction 0.5 --rolling-model elastic_plastic
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.4 ""
# C0 (~15 s) the calibrated soil on the Eq. 6 bed (s4_r45_eq6's set-up: R = 45 mm, seed 1, levelled,
# 0.05 of Rayleigh, buffered, struts on), 0.4 s (0.25 s when first written; lengthened after the tiny-bed
# preview, in which the pads were still sinking at 0.14 s). FIRST PREDICTION: pad penetration 30-100 mm (best guess
# 60), peak leg force 90-125 kN (best guess 105), the second stage crushing, COM descent 220-320 mm,
# no rebound (cabin v_z at 0.25 s within +-0.3 m/s), landing time 0.05-0.12 s. Reason (Terzaghi with
# Vesic's factors for a 0.45 m circular pad, gamma = 7.85 kN/m^3): at 47.6 deg N_gamma = 456, N_q =
# 207, so q_ult = 0.5 gamma B N_gamma s_gamma + gamma z N_q s_q ~ 0.49 MPa + 3.4 MPa/m z: a pad
# carries 78 kN at the surface and 90 kN at 25 mm, more than the 50 kN first stage; so the soil
# stops the pads within a few cm once the shear is mobilised (a few % of B in a dense bed, more for
# these soft grains: hence 30-100 mm) and the buffers must take the ~0.2 m of COM travel the
# 57.7 kJ needs: both stages crush, as on the bonded bed, but the plastic soil returns nothing.
# REVISED after the CPU preview on the tiny bed (docs/validation.md; at mu_r = 0.3 the soil was
# strong at its peak, ~42 deg, then ~31 deg at 0.3-0.4 m): for MU_R near 0.3 pads 0.3-0.7 m, peak
# leg force 55-75 kN, the first stage crushing and the second not, no punch-through, no rebound;
# for a MU_R well above 0.3 the first prediction's regime becomes possible.
run5 s5_r45_eq6_mu           calibrated 0.045 1 0.05 1e-5 $S5_SOIL --rolling-friction "${MU_R:-0}"
# C1 (~12 s) the control: the same soil at mu_r = 0 (the old unbonded soil), same bed, 0.5 s.
# PREDICTION: no punch-through on the 1.94 m bed but deep: pads 0.7-1.1 m (best guess 0.9 m), leg
# force 30-50 kN (below the 50 kN first stage: the buffers hardly stroke), landing time 0.2-0.35 s,
# no rebound. Reason: the same bearing model reproduces the unbonded lunar runs' 0.78 m with an
# effective phi ~ 30 deg (N_q s_q = 29 against 436 at 47.6 deg); on Earth gamma is 6x larger and
# the energy 7x (57.7 kJ + the weight's work): 4 pads give 15 kN + 145 kN/m z, stopping at ~1.0 m,
# less as the rigid floor (then ~2 B below the pads) stiffens the bed. Should a pad reach the
# floor, the driver stops with rc 4 and a "punch-through" diagnosis.
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.5 ""
run5 s5_r45_eq6_mu0          mu_r0      0.045 1 0.05 1e-5 $S5_SOIL --rolling-friction 0
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.4 ""
# C2 (~28 s) C0 at the flexible level (the paper's structural level). PREDICTION: within +-5 % of C0 in
# force, +-3 % in penetration (S1/S0b and S3/S2 moved +2.6/-0.9 and -0.2/+0.8 %).
run5 s5_r45_eq6_mu_flexible  calibrated 0.045 1 0.05 1e-5 $S5_SOIL --rolling-friction "${MU_R:-0}" --fidelity flexible --threads "$THREADS"
geometry "$MOON_MARGIN" "$MOON_DEPTH" 1.0 "_moon"
# C3 (~21 s) the lunar 4-0 (1000 kg, 4 m/s, g = 1.63, 1.0 s) on its Eq. 6 bed (s4_moon_r45_eq6's) with
# the calibrated soil. PREDICTION: COM descent 100-300 mm (best guess 170; the paper ~450), pads
# 100-300 mm, peak total force 60-150 kN (leg 15-40 kN: the buffers idle), landing time 0.05-0.2 s
# of fast stopping (the paper ~0.6 s), no rebound (cabin v_z at 1.0 s within +-0.1 m/s). Reason:
# with the bearing model that gives the unbonded 0.78 m at phi ~ 30 deg, the dominant depth term
# N_q s_q grows 15x at 47.6 deg, so z ~ 0.78 / sqrt(15) = 0.20 m, 0.11 m with the N_gamma term
# too; the paper's ~450 mm corresponds to phi = 36 deg in the same model (e.g. Terzaghi's local
# shear, tan phi' = 2/3 tan 47.6 deg: 0.46 m). So a bed that really carries 47.6 deg is predicted
# to stop the lander at about half the paper's depth or less.
run5 s5_moon_r45_eq6_mu      calibrated 0.045 1 0.05 1e-5 $S5_SOIL --rolling-friction "${MU_R:-0}" $MOON
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.4 ""
# C4 (~16 s) time-step check of C0 at 0.025 of Rayleigh (the validation's sensitivity requirement).
# PREDICTION: within 3 % of C0 in penetration and COM descent, 7 % in the peak force (the bonded
# checks: 1-3 % and up to 7 % for the contact-scale peak); the constant-torque model's chatter is a
# per-step sign flip, so it is the quantity most likely to move with the step.
run5 s5_r45_eq6_mu_dt025     calibrated 0.045 1 0.025 1e-5 $S5_SOIL --rolling-friction "${MU_R:-0}"
# C5 (~8 s) particle size: R = 60 mm on the Eq. 6 bed (~93 k spheres). PREDICTION: within 20 % of
# C0 in penetration, 0 to +20 % in force (the bonded beds: 60 mm was 20 % high in force, -11 % in
# penetration): the 0.45 m pad spans 3.75 diameters at 60 mm against 5 at 45 mm, so its shear
# mechanism is resolved more coarsely; the friction angle of the packing itself should not change.
# (R = 35 mm, ~470 k spheres, ~30 s, was left out: its CPU dry run would need a 37 k-sphere tiny
# bed, ~10 min on the shared machine, and the bonded R = 35/45 pair already showed 45 mm converged.)
run5 s5_r60_eq6_mu           calibrated 0.060 1 0.05 1e-5 $S5_SOIL --rolling-friction "${MU_R:-0}"
# C6 (~15 s) bed-to-bed scatter: C0 on the second deposition. PREDICTION: within 8 % of C0 in force
# and penetration (the bonded Eq. 6 pair: 4-5 %; the unbonded soil's peak is set by the grain
# skeleton under the pad, more random than the bonded skeleton).
run5 s5_r45_eq6_mu_seed2     calibrated 0.045 2 0.05 1e-5 $S5_SOIL --rolling-friction "${MU_R:-0}"
geometry "$MOON_MARGIN" "$MOON_DEPTH" 1.0 "_moon"
# C7 (~17 s) the lunar control: C3 at mu_r = 0 through this driver (the paper scene with the same
# unbonded soil gave 777 mm on its own bed with touchdown run, docs/landing.md). PREDICTION: COM
# descent 650-900 mm, pads 0.75-1.0 m, peak total force 40-60 kN.
run5 s5_moon_r45_eq6_mu0     mu_r0      0.045 1 0.05 1e-5 $S5_SOIL --rolling-friction 0 $MOON

# --- Session 4 rows (docs/validation.md, "Pending GPU rows (session 4)"), first in priority; run
# only them with ONLY='s4_'. Each comment: what the row tests, then the PREDICTION made before any
# GPU run. Since fac407d the struts touch the soil by default (lander.strut_contacts: capsule
# chains); rows 1-12 below were measured before, footpads only (116.0 kN, mean pad penetration
# 169.7 mm, second stage crushing on every leg with the buffer force at its 90 kN plateau, cabin
# rebounding at +1.36 m/s). S0a reproduces that model, S0b is the baseline with struts that S1-S6
# are compared with (relative changes), all in the same call on the same build.
# Estimated H100 wall times from the measured rows below (1.0 ms/step at 40 k spheres, 0.8 ms/step
# at 0.025; GPU deposition 0.6 s for 41 k spheres) and the paper scene (188 k spheres 0.81 ms/step;
# the 13 FEM structures in parallel +1.9 ms/step, docs/landing.md): ~120 s for the nine, ~240 s
# at twice that; with the twelve rows below (46 s measured) inside the 420 s budget.

geometry "${MARGIN:-0.5}" "${DEPTH:-0.8}" 0.15 ""
# S0a (~3 s) row 1's model (footpads only) on this build. PREDICTION: row 1 to every printed digit (116.0 kN,
# 169.7 / 224.4 mm, 2049 broken bonds): the same code path, and the GPU reproduced the CPU bitwise.
run s4_r45_footpads_only      primary 0.045 1 0.05  1e-5 --no-strut-contacts
# S0b (~4 s) the struts touch the soil (the default now). PREDICTION against S0a (first written: pad force 0
# to -10 %, penetration -5 to -15 %, strut force 5-20 kN per leg; REVISED after the CPU preview on a tiny bed,
# docs/validation.md, gave 1.0 kN on one leg and the same pad results): pad results within 1 %, strut force
# a few kN at most: the lower cylinder ends at the ankle above the dish's centre and, at 34 degrees, leaves
# the dish's footprint (radius 0.225 m) only 0.33 m above it, so the soil it could touch is the crater's rim.
run s4_r45_struts             primary 0.045 1 0.05  1e-5
# S1 (~8 s) the paper's structural level (FEM dishes, cabin skin, strut beams on the bodies; no structure
# damping: the paper gives none) on row 1's bed. PREDICTION against S0b: force within +-5 % (110-122 kN, best guess
# -1 %), penetration within +-3 %, second stage still crushing: the structures ride one-way on the bodies
# (the buffers' load path is the buffered level's); the rim-held 2 mm dish deflects ~0.1 mm as a membrane
# under 116 kN and ~1-2 mm in local dents under single spheres (shallow-shell point load), against 170 mm;
# the leg force is capped by the 90 kN stage; on the lunar quick bed this level moved forces by 0.1-1 %;
# +-5 % is how much a contact-scale peak moves between near-identical trajectories (rows 1 / 5: 2 %).
run s4_r45_flexible              primary 0.045 1 0.05  1e-5 --fidelity flexible --threads "$THREADS"
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.15 ""
# S2 (~15 s) the Eq. 6 paper-size bed (above), buffered. PREDICTION against S0b: force 110-122 kN (no systematic change:
# the 90 kN stage caps it; depth 0.8 -> 1.2 m gave +0.8 %), penetration 150-185 mm, best guess -5 % (the
# 1.2 m deep and 1.0 m wide beds gave -8 % / -7 %, within the bed-to-bed scatter): the gap to 80 kN /
# 90 mm is the bed's elasticity and the second stage, not the domain.
run s4_r45_eq6                   primary 0.045 1 0.05  1e-5
# S3 (~13 s) the flexible lander on the Eq. 6 bed. PREDICTION: S2 within +-5 % in force, +-3 % in penetration (as S1).
run s4_r45_eq6_flexible          primary 0.045 1 0.05  1e-5 --fidelity flexible --threads "$THREADS"
geometry "${MARGIN:-0.5}" "${DEPTH:-0.8}" 0.15 ""
# S4 (~14 s) time-step check of the flexible level (shells at the DEM step, implicit exchange). PREDICTION:
# within 3 % of S1 in penetration and 5 % in force, as the buffered level (116.0 -> 118.2 kN, 169.7 -> 174.2 mm).
run s4_r45_flexible_dt025        primary 0.045 1 0.025 1e-5 --fidelity flexible --threads "$THREADS"
geometry "$EQ6_MARGIN" "$EQ6_DEPTH" 0.15 ""
# S5 (~20 s) the closest we can read the paper's own set-up: Eq. 6 bed, flexible lander, and the bond acting
# in parallel with the damped Hertz-Mindlin contact (EDEM's bonding: bond forces "in addition to the Base
# Contact Model"; PFC's linearpbond alike; chosen from the codes, not from the drop), at the parallel row's
# 0.025 step. PREDICTION: against S3 force -3 to -8 % (the 0.06 s CPU check: -5 %), penetration -5 to -15 %
# (the bonded pairs' Hertz stiffness adds in compression), smaller rebound (e = 0.35 damping on bonded
# pairs); the second stage still crushes, so the force stays above 90 kN: still outside 10 %.
run s4_r45_eq6_parallel_flexible parallel 0.045 1 0.025 1e-5 --bond-contact-in-parallel --fidelity flexible --threads "$THREADS"
# S6 (~15 s) bed-to-bed scatter on the Eq. 6 bed (second deposition). PREDICTION: within 5 % of S2 in force
# and 8 % in penetration (rows 1 and 9 on the 0.8 m bed: 5 % / 4 %).
run s4_r45_eq6_seed2             primary 0.045 2 0.05  1e-5
geometry "$MOON_MARGIN" "$MOON_DEPTH" 0.7 "_moon"
# S7 (~30 s) the lunar 4-0 trend check (1000 kg, 4 m/s, g = 1.63, 0.7 s; docs/validation.md "Trend check")
# at the paper's R on its Eq. 6 bed (D = 1.772 m: 8.395 x 8.395 x 1.772 m, ~190 k spheres), buffered, against
# the paper's ~450 mm COM descent and ~0.6 s landing time. PREDICTION: COM descent 70-110 mm (moon_r60 on
# 0.8 m: 84 mm), descent over in 0.03-0.05 s, rebound above 1.5 m/s: the trend still not reproduced, since
# the bed's elasticity comes from the bond law, not from the bed's size.
run s4_moon_r45_eq6              primary 0.045 1 0.05  1e-5 $MOON
geometry "${MARGIN:-0.5}" "${DEPTH:-0.8}" 0.15 ""

# Priority order. 1: the main run (against the CPU reference's 116.0 kN / 169.7 mm, which had the
# same configuration on a CPU-deposited bed). 2-4: the readings on the same bed. 5: the primary at
# the readings' step. 6-7: particle size. 8: the literal reading (on the CPU check its bonded bed
# collapsed under its own weight; expected to stop early). 9-11: a second deposition (bed-to-bed
# scatter).
run r45_primary         primary 0.045 1 0.05  1e-5
run r45_matched         matched 0.045 1 0.025 1e-5 --bond-modulus "$MATCHED_EB"
run r45_parallel        parallel 0.045 1 0.025 1e-5 --bond-contact-in-parallel
run r45_xi1             xi1     0.045 1 0.025 1e-5 --bond-poisson-ratio "$XI1_NU"
run r45_mindlin         mindlin 0.045 1 0.025 1e-5 --bond-poisson-ratio "$MINDLIN_NU"
run r45_primary_dt025   primary 0.045 1 0.025 1e-5
run r60_primary         primary 0.060 1 0.05  1e-6
run r35_primary         primary 0.035 1 0.05  1e-5
run r45_literal         literal 0.045 1 0.05  1e-5 --bond-modulus "$LITERAL_EB"
run r45_primary_seed2   primary 0.045 2 0.05  1e-5
run r45_matched_seed2   matched 0.045 2 0.025 1e-5 --bond-modulus "$MATCHED_EB"
run r45_xi1_seed2       xi1     0.045 2 0.025 1e-5 --bond-poisson-ratio "$XI1_NU"
log "done"
column -s, -t <"$OUTDIR/runs.csv" | cut -c1-250 | tee -a "$OUTDIR/sweep.txt"
# The report's table (runs that wrote a summary; a run stopped by a blow-up writes none).
stems=()
for y in "$OUTDIR"/*.yaml; do [[ -f $y && -f ${y%.yaml}.csv ]] && stems+=("${y%.yaml}"); done
if command -v python3 >/dev/null && (( ${#stems[@]} > 0 )); then
  python3 validation/analyse_drop.py "${stems[@]}" >"$OUTDIR/table.md" 2>&1 && cat "$OUTDIR/table.md" | tee -a "$OUTDIR/sweep.txt"
fi
