#!/usr/bin/env bash
# Builds and checks the CUDA backend on a machine with a GPU, in one go (docs/verification/
# cuda.md, docs/performance.md). Stages, in order, any subset:
#   build     configure build/dev (CUDA required, sm_90, warnings as errors) and build the GPU
#             tests and the benchmark
#   tests     the GPU tests (label gpu) and the regression goldens (CUDA double and mixed
#             variants), their summary
#   mixedstudy  the mixed-precision accuracy study on the device (aggregates over seeds, energy
#             closure, breakage avalanche: docs/verification/cuda.md)
#   bench     the standard dense-bed benchmark (double, mixed; no rebuild, rebuild every 10)
#   sweep     the benchmark with the scaling sweep 1e4 .. 1e7 spheres and the stream path
#   memcheck  compute-sanitizer memcheck on a small selection of the GPU tests
#   memcheck2 memcheck (and racecheck) of the bond, absorbing, mesh and capsule kernels
#   racecheck compute-sanitizer racecheck and synccheck on a small selection
#   meshbench the cost of the mesh-wall exchange per coupled step (4 footpads x 600 triangles),
#             then with the lander's 16 strut capsule chains (--struts)
#   variants  the benchmark of builds with other block sizes / register caps (standard bed only)
# Logs go to $OUT (or ./device_out). Usage: cuda/scripts/device_check.sh build tests bench
# BUILD=<dir> uses binaries built elsewhere (default build/dev; without the build stage they must
# exist there).
set -u
OUT=${OUT:-$PWD/device_out}
mkdir -p "$OUT"
JOBS=$(nproc)
BUILD=${BUILD:-build/dev}
stages="$*"
has() { [[ " $stages " == *" $1 "* ]]; }
log() { echo "== $* ($(date +%T))" | tee -a "$OUT/summary.txt"; }

log "stages: $stages"
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.sm,clocks.mem --format=csv \
  2>&1 | tee -a "$OUT/summary.txt"

configure() {  # configure <dir> [extra cmake args]
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTOUCHDOWN_REQUIRE_CUDA=ON \
    -DCMAKE_CUDA_ARCHITECTURES=90 -DTOUCHDOWN_WARNINGS_AS_ERRORS=ON "$@" >"$OUT/configure_$(basename "$dir").log" 2>&1
}

TESTS="backend_third_law_gpu_test backend_contact_history_gpu_test backend_clump_gpu_test backend_rolling_gpu_test backend_regolith_gpu_test backend_bond_restart_gpu_test backend_mesh_gpu_test backend_capsule_gpu_test backend_coupled_gpu_test backend_coupled_capsule_gpu_test backend_equivalence_gpu_test backend_special_cases_gpu_test backend_impact_gpu_test"
if has build; then
  log "configure and build"
  configure $BUILD -DTOUCHDOWN_CUDA_BLOCK_SIZE=128 -DTOUCHDOWN_CUDA_STEP_MIN_BLOCKS=3 \
    || { tail -30 "$OUT/configure_dev.log"; exit 1; }
  cmake --build $BUILD -j"$JOBS" --target $TESTS regression_golden_test \
    backend_mixed_precision_study_gpu touchdown_cuda_bench touchdown_cuda_mesh_exchange_bench \
    >"$OUT/build.log" 2>&1 \
    || { grep -E "error|Error" "$OUT/build.log" | head -40; exit 1; }
  log "built"
fi

T=$BUILD/verification/backends
if has tests; then
  log "GPU tests"
  for t in $TESTS; do
    timeout 600 "$T/$t" >"$OUT/$t.log" 2>&1
    echo "$t: rc=$? $(grep -E '^\[  (PASSED|FAILED|SKIPPED) ' "$OUT/$t.log" | tr '\n' ' ')" \
      | tee -a "$OUT/summary.txt"
    grep -E "FAILED|Failure" "$OUT/$t.log" | head -20 | tee -a "$OUT/summary.txt"
  done
  # The goldens: cuda_double and cuda_mixed variants (the CPU variants run in CI). The test reads
  # regression/goldens from TOUCHDOWN_GOLDEN_DIR when set (binaries built in another checkout), else
  # from the source path it was built in.
  export TOUCHDOWN_GOLDEN_DIR=$PWD/regression/goldens
  timeout 600 "$BUILD/regression/regression_golden_test" --gtest_filter='*cuda*' \
    >"$OUT/regression_golden_test.log" 2>&1
  echo "regression_golden_test (cuda variants): rc=$? $(grep -E '^\[  (PASSED|FAILED|SKIPPED) ' "$OUT/regression_golden_test.log" | tr '\n' ' ')" \
    | tee -a "$OUT/summary.txt"
  grep -E "FAILED|Failure|differs by" "$OUT/regression_golden_test.log" | head -20 | tee -a "$OUT/summary.txt"
fi
if has mixedstudy; then
  log "mixed-precision study on the device"
  timeout 600 "$T/backend_mixed_precision_study_gpu" >"$OUT/mixed_study.log" 2>&1
  echo "mixed study rc=$?" | tee -a "$OUT/summary.txt"
  cat "$OUT/mixed_study.log" | tee -a "$OUT/summary.txt"
fi

B=$BUILD/bench/cuda/touchdown_cuda_bench
if has bench; then
  log "benchmark: standard bed"
  timeout 600 $B --csv "$OUT/bench.csv" >"$OUT/bench.log" 2>&1
  echo "bench rc=$?" | tee -a "$OUT/summary.txt"
  sed -n '/^| case/,$p' "$OUT/bench.log" | tee -a "$OUT/summary.txt"
fi
if has meshbench; then
  log "benchmark: mesh-wall exchange"
  timeout 300 $BUILD/bench/cuda/touchdown_cuda_mesh_exchange_bench >"$OUT/meshbench.log" 2>&1
  echo "meshbench rc=$?" | tee -a "$OUT/summary.txt"
  cat "$OUT/meshbench.log" | tee -a "$OUT/summary.txt"
  log "benchmark: the coupled landing's step (4 footpads + 16 strut capsule chains, all its reads)"
  timeout 300 $BUILD/bench/cuda/touchdown_cuda_mesh_exchange_bench --struts \
    >"$OUT/meshbench_struts.log" 2>&1
  echo "meshbench --struts rc=$?" | tee -a "$OUT/summary.txt"
  cat "$OUT/meshbench_struts.log" | tee -a "$OUT/summary.txt"
fi
if has sweep; then
  log "benchmark: sweep and stream path"
  timeout 900 $B --sweep --stream --reps 2 --csv "$OUT/sweep.csv" >"$OUT/sweep.log" 2>&1
  echo "sweep rc=$?" | tee -a "$OUT/summary.txt"
  sed -n '/^| case/,$p' "$OUT/sweep.log" | tee -a "$OUT/summary.txt"
fi
if has memcheck; then
  log "memcheck"
  timeout 240 compute-sanitizer --tool memcheck --leak-check full --error-exitcode 9 \
    "$T/backend_special_cases_gpu_test" --gtest_filter="Targets/SpecialCases.*/device_double" \
    >"$OUT/memcheck_special.log" 2>&1
  echo "memcheck special cases: rc=$? $(grep -E 'ERROR SUMMARY' "$OUT/memcheck_special.log")" | tee -a "$OUT/summary.txt"
  timeout 240 compute-sanitizer --tool memcheck --error-exitcode 9 \
    "$T/backend_equivalence_gpu_test" \
    --gtest_filter="*OneStep*device_double_periodic_chute*:*OneStep*device_mixed_walled_bed*:*ThreeHundred*device_double_walled_bed*" \
    >"$OUT/memcheck_equivalence.log" 2>&1
  echo "memcheck equivalence: rc=$? $(grep -E 'ERROR SUMMARY' "$OUT/memcheck_equivalence.log")" | tee -a "$OUT/summary.txt"
fi
if has memcheck2; then
  log "memcheck of the bond, absorbing and mesh kernels"
  timeout 240 compute-sanitizer --tool memcheck --error-exitcode 9 \
    "$T/backend_regolith_gpu_test" \
    --gtest_filter="*OneStep*device_double_absorbing_bonded_column*:*OneStep*device_mixed_breaking*" \
    >"$OUT/memcheck_regolith.log" 2>&1
  echo "memcheck regolith: rc=$? $(grep -E 'ERROR SUMMARY' "$OUT/memcheck_regolith.log")" | tee -a "$OUT/summary.txt"
  timeout 240 compute-sanitizer --tool memcheck --error-exitcode 9 \
    "$T/backend_mesh_gpu_test" \
    --gtest_filter="*OneCoupledStep*device_double:*PoolGrows*device_double" \
    >"$OUT/memcheck_mesh.log" 2>&1
  echo "memcheck mesh: rc=$? $(grep -E 'ERROR SUMMARY' "$OUT/memcheck_mesh.log")" | tee -a "$OUT/summary.txt"
  timeout 240 compute-sanitizer --tool racecheck --error-exitcode 9 \
    "$T/backend_mesh_gpu_test" --gtest_filter="*OneCoupledStep*device_double" \
    >"$OUT/racecheck_mesh.log" 2>&1
  echo "racecheck mesh: rc=$? $(grep -E 'RACECHECK SUMMARY|ERROR SUMMARY' "$OUT/racecheck_mesh.log" | tr '\n' ' ')" | tee -a "$OUT/summary.txt"
  timeout 300 compute-sanitizer --tool memcheck --error-exitcode 9 \
    "$T/backend_capsule_gpu_test" \
    --gtest_filter="*OneCoupledStep*device_double:*PoolsGrow*device_double:*Alarms*device_double" \
    >"$OUT/memcheck_capsule.log" 2>&1
  echo "memcheck capsule: rc=$? $(grep -E 'ERROR SUMMARY' "$OUT/memcheck_capsule.log")" | tee -a "$OUT/summary.txt"
  timeout 240 compute-sanitizer --tool racecheck --error-exitcode 9 \
    "$T/backend_capsule_gpu_test" --gtest_filter="*OneCoupledStep*device_double" \
    >"$OUT/racecheck_capsule.log" 2>&1
  echo "racecheck capsule: rc=$? $(grep -E 'RACECHECK SUMMARY|ERROR SUMMARY' "$OUT/racecheck_capsule.log" | tr '\n' ' ')" | tee -a "$OUT/summary.txt"
fi
if has racecheck; then
  log "racecheck"
  timeout 240 compute-sanitizer --tool racecheck --error-exitcode 9 \
    "$T/backend_equivalence_gpu_test" \
    --gtest_filter="*OneStep*device_double_walled_bed*:*OneStep*device_mixed_periodic_chute*" \
    >"$OUT/racecheck.log" 2>&1
  echo "racecheck: rc=$? $(grep -E 'RACECHECK SUMMARY|ERROR SUMMARY' "$OUT/racecheck.log" | tr '\n' ' ')" | tee -a "$OUT/summary.txt"
  for target in device_double device_double_stream device_mixed; do
    timeout 240 compute-sanitizer --tool synccheck --error-exitcode 9 --print-limit 3 \
      "$T/backend_special_cases_gpu_test" --gtest_filter="Targets/SpecialCases.*/$target" \
      >"$OUT/synccheck_$target.log" 2>&1
    echo "synccheck special cases $target: rc=$? $(grep -E 'ERROR SUMMARY' "$OUT/synccheck_$target.log")" | tee -a "$OUT/summary.txt"
    grep -m3 -A3 "Barrier error" "$OUT/synccheck_$target.log" | tee -a "$OUT/summary.txt"
  done
  timeout 240 compute-sanitizer --tool synccheck --error-exitcode 9 --print-limit 3 \
    "$T/backend_equivalence_gpu_test" --gtest_filter="*ThreeHundred*device_double_periodic_bed*" \
    >"$OUT/synccheck_equivalence.log" 2>&1
  echo "synccheck equivalence (30 graph rebuilds): rc=$? $(grep -E 'ERROR SUMMARY' "$OUT/synccheck_equivalence.log")" | tee -a "$OUT/summary.txt"
fi

if has variants; then
  # Block size and blocks per multiprocessor, as "B_M" pairs (default build: 128 and 3), or
  # "B_M_X" with X the mixed-precision step kernel's own cap (default build: 4 at 128 and 3); a
  # "_fast" suffix compiles with -prec-div=false -prec-sqrt=false -ftz=true (approximate float
  # division and square root: it changes only the mixed kernels' contact law; the double kernels
  # have no float division or square root). Run 5 of docs/performance-cuda.md: VARIANTS="128_3_3 128_3_5 128_3_4_fast".
  for v in ${VARIANTS:-64_6 128_4 256_1}; do
    fast=
    if [[ $v == *_fast ]]; then fast=1; v=${v%_fast}; fi
    v=${v//_/ }
    set -- $v
    name=b$1_m$2${3:+_x$3}${fast:+_fast}
    dir=build/dev_$name
    flags="${3:+-DTOUCHDOWN_CUDA_STEP_MIN_BLOCKS_MIXED=$3}${fast:+ -prec-div=false -prec-sqrt=false -ftz=true}"
    log "variant block $1, min blocks $2${3:+, mixed min blocks $3}${fast:+, approximate float division and square root}"
    configure "$dir" -DTOUCHDOWN_CUDA_BLOCK_SIZE=$1 -DTOUCHDOWN_CUDA_STEP_MIN_BLOCKS=$2 \
      "-DCMAKE_CUDA_FLAGS=$flags" -DTOUCHDOWN_BUILD_TESTS=OFF || continue
    cmake --build "$dir" -j"$JOBS" --target touchdown_cuda_bench >"$OUT/build_$name.log" 2>&1 || continue
    timeout 300 "$dir/bench/cuda/touchdown_cuda_bench" --reps 2 >"$OUT/bench_$name.log" 2>&1
    sed -n '/^| case/,$p' "$OUT/bench_$name.log" | tee -a "$OUT/summary.txt"
  done
fi
log "done"
# At most 8 files come back from $OUT: pack the logs into one archive.
# One archive per invocation (named by its stages), so that a second invocation with the same OUT
# keeps the first one's logs.
archive=logs_$(echo $stages | tr ' ' '_').tar.gz
tar -czf "$OUT/$archive" -C "$OUT" --exclude='logs*.tar.gz' --exclude=summary.txt --exclude='*.csv' . 2>/dev/null
find "$OUT" -name '*.log' -delete
