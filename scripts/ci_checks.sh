#!/usr/bin/env bash
# CI checks beyond the test suite (run by .ci/run after scripts/test.sh):
#  1. the spec fuzzer (tests/fuzz/spec_fuzz.cpp) on the Release build, for at
#     most SDGFRAC_FUZZ_SECONDS (default 60) from the corpus in tests/fuzz/corpus;
#  2. an AddressSanitizer + UndefinedBehaviorSanitizer build (Debug, -O1) in
#     ./build-asan of only what the fast subset needs, and that subset (the
#     SDG / fracture numerics uninstrumented, see SDGFRAC_SANITIZE).
#  3. clang-tidy (.clang-tidy) on the .cpp files changed against main
#     (scripts/tidy.sh; on main, those of the last commit).
# Usage: scripts/ci_checks.sh [fuzz|sanitize|tidy]...   (default: all three)
set -euo pipefail
cd "$(dirname "$0")/.."
jobs=$(nproc 2>/dev/null || echo 2)
steps=("$@")
[ ${#steps[@]} -eq 0 ] && steps=(fuzz sanitize tidy)

# The fast subset: input checking, the store and its faults, the mesh limits,
# the precision stop rule, the spec template and the work estimate.
subset='^(cli\.(input_limits|campaign_errors|mesh_command|store_faults)|fuzz\.spec_short|(Units|Errors|MeshLimits|CampaignSpec|RealisationSpec|Store|StoreLock|PrepareStore|ResultDefect|Seeds|Distribution|StopRule|SpecTemplate|WorkEstimate)\..*)$'

for step in "${steps[@]}"; do
  case "$step" in
    fuzz)
      bash scripts/build.sh spec_fuzz
      ./build/tests/spec_fuzz tests/fuzz/corpus --seconds "${SDGFRAC_FUZZ_SECONDS:-60}" --iterations 1000000000 \
        --seed "${SDGFRAC_FUZZ_SEED:-1}" --failures build/fuzz-failures
      ;;
    sanitize)
      # Debug at -O1; -fsanitize=address,undefined on the input, store and mesh
      # layers and their tests (SDGFRAC_SANITIZE in CMakeLists.txt).
      cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DSDGFRAC_BUILD_BENCH=OFF -DSDGFRAC_WITH_MPI=OFF \
        -DSDGFRAC_ARCH= -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" -DCMAKE_C_FLAGS_DEBUG="-O1 -g1" \
        -DSDGFRAC_SANITIZE=address,undefined > build-asan-configure.log 2>&1 ||
        { cat build-asan-configure.log; exit 1; }
      cmake --build build-asan -j"$jobs" --target sdgfrac spec_fuzz test_common test_mesh test_driver
      # Leaks are not checked: CGAL, HDF5 and Open MPI keep allocations until exit.
      export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
      export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
      (cd build-asan && ctest --output-on-failure -j"$jobs" --timeout 900 -R "$subset")
      ;;
    tidy)
      bash scripts/tidy.sh
      ;;
    *) echo "ci_checks: unknown step $step (fuzz, sanitize, tidy)" >&2; exit 2 ;;
  esac
done
