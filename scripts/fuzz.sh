#!/usr/bin/env bash
# Long libFuzzer run of one reader: scripts/fuzz.sh TARGET [SECONDS] [extra libFuzzer flags...]
#   TARGET: airframe | pcd | world_spec | point | weights | dataset | runtime_config | msp |
#           mavlink | fcu_endpoint (tests/fuzz/)
#   SECONDS: time budget (default 600); RUNS=N stops after N executions instead (e.g. RUNS=1000000).
# Builds the small clang fuzz tree in build/fuzz if needed. The growing corpus lives in
# build/fuzz/corpus/TARGET (kept between runs; the checked-in seeds are read, never written);
# crashes, leaks, timeouts and OOMs are written to build/fuzz/artifacts/TARGET/. A crash exits
# non-zero: fix the reader, then add the artifact to tests/fuzz/corpus/TARGET/ as a regression.
set -euo pipefail
cd "$(dirname "$0")/.."
target=${1:?usage: scripts/fuzz.sh TARGET [SECONDS] [libFuzzer flags...]}
seconds=${2:-600}
shift $(($# >= 2 ? 2 : 1))
seeds=tests/fuzz/corpus/$target
[ -d "$seeds" ] || { echo "fuzz.sh: no target '$target' (no $seeds)" >&2; exit 2; }
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
if [ ! -f build/fuzz/CMakeCache.txt ]; then
  cmake -S . -B build/fuzz -DLOONG_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug -DCMAKE_C_COMPILER=clang \
    -DCMAKE_CXX_COMPILER=clang++ -DLOONG_BUILD_BENCH=OFF >/dev/null
fi
cmake --build build/fuzz -j2 --target "fuzz_$target" >/dev/null
work=build/fuzz/corpus/$target
artifacts=build/fuzz/artifacts/$target
mkdir -p "$work" "$artifacts"
limit=(-max_total_time="$seconds")
[ -n "${RUNS:-}" ] && limit=(-runs="$RUNS")
exec "build/fuzz/tests/fuzz/fuzz_$target" "$work" "$seeds" "${limit[@]}" -max_len=4096 \
  -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$artifacts/" "$@"
