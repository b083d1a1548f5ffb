#!/usr/bin/env bash
# The main job: installs dependencies, builds Release, runs the default demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
# ccache keyed on paths relative to the checkout, so a fresh clone elsewhere reuses objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/release -j2 --target loong
./build/release/cli/loong demo --out out/demo "$@"
