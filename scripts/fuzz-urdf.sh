#!/usr/bin/env bash
# Fuzzes the URDF importer with libFuzzer (clang-14, ASan + UBSan) for SECONDS seconds
# (default 180), starting from the exported presets. Not part of CI or the normal build.
#
#   scripts/fuzz-urdf.sh [SECONDS]
#
# Builds into build/fuzz; the corpus grows in build/fuzz/corpus, crashes land in
# build/fuzz/artifacts. Needs clang-14 and libclang-rt-14-dev.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-180}
build=build/fuzz
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g -O1"
# As MS_SANITIZE does: Eigen and the prebuilt libpagmo must agree on aligned allocation.
flags="$flags -DEIGEN_MALLOC_ALREADY_ALIGNED=1"

cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DMS_BUILD_GUI=OFF -DMS_BUILD_TESTS=OFF -DMS_BUILD_BENCHMARKS=OFF -DMS_BUILD_SYMBOLIC=OFF \
  -DMS_BUILD_URDF=ON -DMS_URDF_FUZZER=ON >/dev/null
cmake --build "$build" --target ms_urdf_fuzzer ms_urdf_fuzz_seeds

# Seed corpus: every preset, exported.
mkdir -p "$build/seeds" "$build/corpus" "$build/artifacts"
"$build/core/urdf/ms_urdf_fuzz_seeds" "$build/seeds" resources/robots/*.json

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
"$build/core/urdf/ms_urdf_fuzzer" "$build/corpus" "$build/seeds" \
  -max_total_time="$seconds" -max_len=16384 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix="$build/artifacts/" -print_final_stats=1
