#!/usr/bin/env bash
# Fuzzes the readers of untrusted files with libFuzzer (clang-14, ASan + UBSan): the
# project-file reader, the URDF importer, and one target for campaign files, drive catalogues
# and timed paths (tests/fuzz/fuzz_inputs.cpp), SECONDS seconds each (default 180). CI runs it
# with a short fixed budget (scripts/test.sh). Seeds: the bundled projects and presets, their
# URDF exports, and the regression inputs in tests/fuzz/regressions/ (those of inputs/ start
# with the byte that chooses the reader). Inputs up to 256 kB, so that deep nesting is reached.
#
#   scripts/fuzz.sh [SECONDS]
#
# Builds into build/fuzz; corpora grow in build/fuzz/corpus-*, crashes land in
# build/fuzz/artifacts and fail the script. Needs clang-14 and libclang-rt-14-dev
# (scripts/install-deps.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-180}
build=build/fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1 -O1"
# As MS_SANITIZE does: Eigen and the prebuilt libpagmo must agree on aligned allocation.
flags="$flags -DEIGEN_MALLOC_ALREADY_ALIGNED=1"

# -O1 -g1 as libFuzzer advises (the build type's own -O2 -g compiles a third longer).
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO=-DNDEBUG -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-DNDEBUG \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DMS_BUILD_GUI=OFF -DMS_BUILD_TESTS=OFF -DMS_BUILD_BENCHMARKS=OFF -DMS_BUILD_SYMBOLIC=OFF \
  -DMS_BUILD_URDF=ON -DMS_URDF_FUZZER=ON -DMS_PROJECT_FUZZER=ON >/dev/null
cmake --build "$build" --target ms_project_fuzzer ms_urdf_fuzzer ms_urdf_fuzz_seeds ms_inputs_fuzzer

mkdir -p "$build/seeds-project" "$build/seeds-urdf" "$build/corpus-project" "$build/corpus-urdf" \
  "$build/seeds-inputs" "$build/corpus-inputs" "$build/artifacts" "$build/folder"
cp resources/robots/*.json resources/examples/*.json tests/fuzz/regressions/project/* \
  "$build/seeds-project/"
"$build/core/urdf/ms_urdf_fuzz_seeds" "$build/seeds-urdf" resources/robots/*.json
cp tests/fuzz/regressions/urdf/* tests/urdf/real/*.urdf "$build/seeds-urdf/"
cp tests/fuzz/regressions/inputs/* "$build/seeds-inputs/"
# The folder a fuzzed campaign's relative paths resolve in.
cp resources/examples/thesis-plate.json "$build/folder/"
export MS_FUZZ_FOLDER="$PWD/$build/folder"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for target in project urdf inputs; do
  echo "== fuzzing the $target reader for $seconds s"
  "$build/$([ $target = urdf ] && echo core/urdf || echo core)/ms_${target}_fuzzer" \
    "$build/corpus-$target" "$build/seeds-$target" \
    -max_total_time="$seconds" -max_len=262144 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$build/artifacts/$target-" -print_final_stats=1 2>&1 | tail -12
done
