#!/usr/bin/env bash
# Reproduces the session-9 device failure of the mixed restarts on the host (docs/verification/
# cuda.md, "Open on the device: mixed-precision restarts"): the emulation's host_executor.cpp is
# recompiled with the mixed contact's lever sum written as nvcc contracted it before 0935dd3,
# fma(w_i, l_i, l_j w_j), and the two restart tests and the third-law test
# (backend_third_law_test.cpp, the direct check) are relinked against it and run. Nothing in
# BUILD is changed (the scratch objects go to a temporary folder).
# Usage: BUILD=build/<emulated build with backend_contact_history_emulated_test,
#        backend_regolith_emulated_test and backend_third_law_emulated_test built>
#        cuda/scripts/fma_probe/reproduce_on_host.sh
set -eu
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=$(cd "${BUILD:?set BUILD to an emulated build folder}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r "$root/cuda/src" "$tmp/src"
python3 - "$tmp/src/step_body.hpp" <<'PY'
import sys
p = sys.argv[1]
s = open(p).read()
old = """  const Vec3f spin_lever =
      uncontracted_product(out.lever_i, omega_i) + uncontracted_product(out.lever_j, omega_j);
"""
new = """  const Vec3f spin_lever = {std::fmaf(omega_i.x, out.lever_i, out.lever_j * omega_j.x),
                            std::fmaf(omega_i.y, out.lever_i, out.lever_j * omega_j.y),
                            std::fmaf(omega_i.z, out.lever_i, out.lever_j * omega_j.z)};
"""
assert s.count(old) == 1, "step_body.hpp's lever sum is not the expected one"
s = s.replace(old, new).replace("#include <cstdint>\n", "#include <cmath>\n#include <cstdint>\n", 1)
open(p, "w").write(s)
PY
cd "$build"
compile=$(ninja -t commands cuda/libtouchdown_cuda_core.a | grep -F "host_executor.cpp.o -c")
compile=${compile//"-I$root/cuda/src"/"-I$tmp/src"}
compile=${compile//"$root/cuda/src/host_executor.cpp"/"$tmp/src/host_executor.cpp"}
compile=$(sed -e 's# -MD -MT [^ ]* -MF [^ ]*##' -e "s# -o [^ ]*host_executor.cpp.o# -o $tmp/host_executor.cpp.o#" <<<"$compile")
bash -c "$compile"
cp cuda/libtouchdown_cuda_core.a "$tmp/"
(cd "$tmp" && ar r libtouchdown_cuda_core.a host_executor.cpp.o)
for t in backend_contact_history backend_regolith backend_third_law; do
  link=$(ninja -t commands "verification/backends/${t}_emulated_test" | tail -1)
  link=${link//"cuda/libtouchdown_cuda_core.a"/"$tmp/libtouchdown_cuda_core.a"}
  link=${link//"-o verification/backends/${t}_emulated_test"/"-o $tmp/${t}_contracted"}
  bash -c "$link"
done
"$tmp/backend_contact_history_contracted" --gtest_filter='*OwnFrame*mixed*' |
  grep -E "differ in any bit|^\[  (PASSED|FAILED)" || true
"$tmp/backend_regolith_contracted" --gtest_filter='*ARestartKeeps*mixed*:*RerunIsBitwise*mixed*' |
  grep -E "Failure|Which is: [1-9]|^\[  (PASSED|FAILED)" || true
"$tmp/backend_third_law_contracted" --gtest_filter='*emulated_mixed*' |
  grep -E "step +[0-9]+:|^\[  (PASSED|FAILED)" || true
