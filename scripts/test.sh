#!/usr/bin/env bash
# Builds the tests (Debug, AddressSanitizer + UBSan) and runs them all with CTest on 2 cores;
# then the small clang fuzz build (the input readers and their libFuzzer targets only, tests/fuzz)
# and its bounded smoke runs.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache keyed on paths relative to the checkout, so a fresh clone elsewhere reuses objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=Debug -DLOONG_SANITIZE=ON >/dev/null
cmake --build build/test -j2
ctest --test-dir build/test -j2 --output-on-failure --timeout 900
# Fuzz smoke runs: a separate clang tree, since libFuzzer needs clang and the main build is GCC.
cmake -S . -B build/fuzz -DLOONG_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DLOONG_BUILD_BENCH=OFF >/dev/null
cmake --build build/fuzz -j2
ctest --test-dir build/fuzz -j2 --output-on-failure --timeout 900
