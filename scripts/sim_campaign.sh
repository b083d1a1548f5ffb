#!/usr/bin/env bash
# Closed-loop campaign of `loong sim` in a Release build: the empty-world 100 m mission (flight
# time against the point-mass bound) and the SUPER map mission (real-time ratio), JSON and
# reports under OUT (default build/rel/campaign). The ratios are simulated time over wall and
# over process CPU time (the machine is shared: the CPU ratio is the one to compare).
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/.." && pwd)"
BUILD="${BUILD:-$ROOT/build/rel}"
OUT="${1:-$BUILD/campaign}"
cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j2 --target loong
mkdir -p "$OUT"
LOONG="$BUILD/cli/loong"
MAP="$ROOT/../shared/data/maps/super_random_map_24_6635.pcd"

"$LOONG" sim --world empty --start 0,-50,1.5 --goal 0,50,1.5 --lidar off \
  --json "$OUT/empty_100m.json" --report "$OUT/empty_100m"
"$LOONG" sim --world "map:$MAP" --start 0,-50,1.5 --goal 0,50,1.5 --reference frontend \
  --time-limit 20 --json "$OUT/super.json" --report "$OUT/super"

python3 - "$OUT" <<'PY'
import json, sys
out = sys.argv[1]
e = json.load(open(f"{out}/empty_100m.json"))
s = json.load(open(f"{out}/super.json"))
print(f"empty 100 m: flight {e['avg_flight_time']} s, bound {e['point_mass_bound']['time']:.3f} s, "
      f"ratio {e.get('flight_time_over_bound')}; body-drag bound {e['body_drag_bound']['time']:.3f} s, "
      f"ratio {e.get('flight_time_over_body_drag_bound')}")
print(f"SUPER map: {s['successes']}/{s['trials']} ({s['per_trial'][0]['outcome']}), "
      f"real-time ratio wall {s['real_time_ratio']:.2f}, CPU {s['real_time_ratio_cpu']:.2f}, "
      f"compute {s['compute_ms_mean']:.2f} / p99 {s['compute_ms_p99']:.2f} ms")
PY
