#!/usr/bin/env bash
# Tests too slow for the default (Debug + ASan/UBSan) run, in a Release build: validate on the
# 4.2 kg RK4 quad fixture with its limits binding, and the clean pass of the seeded-Jacobian
# mutation test. Out of .ci/run; run before changing validation, the generator or templates/sqp.
#   bash scripts/long-tests.sh
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j2 --target loong validation_airframes_test validation_mutation_test >/dev/null
export LOONG_LONG_TESTS=1
build/release/tests/validation/validation_airframes_test --gtest_filter='Unseen/*'
build/release/tests/validation/validation_mutation_test --gtest_filter='*ActiveRows*'
