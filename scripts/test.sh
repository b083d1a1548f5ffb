#!/usr/bin/env bash
# Builds the tests (Debug, AddressSanitizer + UBSan) and runs them all with CTest on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache keyed on paths relative to the checkout, so a fresh clone elsewhere reuses objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake -S . -B build/test -DCMAKE_BUILD_TYPE=Debug -DLOONG_SANITIZE=ON >/dev/null
cmake --build build/test -j2
ctest --test-dir build/test -j2 --output-on-failure --timeout 900
