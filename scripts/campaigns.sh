#!/usr/bin/env bash
# The paper's closed-loop missions as 10-trial campaigns (issue 13), out of the default test run.
# Release build; every line of the printed table comes from `loong sim --json` of its row.
#   bash scripts/campaigns.sh [OUT_DIR] [TRIALS]        (default out/campaigns, 10)
#   SENSORS="generic360 mid360" bash scripts/campaigns.sh   also the real vehicle's Mid-360
#   CONFIG=FILE bash scripts/campaigns.sh                   every row with `--config FILE`
#   ROWS="empty forest_high_speed" bash scripts/campaigns.sh only these rows (default: all)
#   SEED=2 bash scripts/campaigns.sh                        trial seed of every row (forests
#                                                           (SEED - 1) * 100 + 1 + trial)
#   LOONG=path/to/loong bash scripts/campaigns.sh           that binary instead of building one
# Rows: empty world (front end vs straight reference; empty_unseen: four other heights,
# directions and a climb), SUPER map on the default (f_max 33) and
# the f_max 25 airframe, a 60 x 60 m forest at v_theta,max 25 m/s ("high-speed") and 8 m/s
# ("dense"), each forest trial with its own start and goal on opposite sides, and the
# time-critical field.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/campaigns}
trials=${2:-10}
seed=${SEED:-1}  # trial seed of every row (the field's layout, the forests' seeds)
sensors=${SENSORS:-generic360}
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true
if [ -n "${LOONG:-}" ]; then
  loong=$LOONG  # a given binary (side-by-side A/B runs of two builds)
else
  cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build/release -j2 --target loong >/dev/null
  loong=build/release/cli/loong
fi
map=../shared/data/maps/super_random_map_24_6635.pcd
mkdir -p "$out/airframes"
# Speed-capped copies of the default airframe (v_theta,max is a bound compiled into the solver).
for v in 25 8; do
  sed -e "s/^name: loong_default /name: loong_v$v /" \
      -e "s/^\(  progress_speed_max:\) *[0-9.]*/\1 $v.0/" airframes/default.yaml > "$out/airframes/v$v.yaml"
done

run() {  # name, then loong sim arguments
  local name=$1; shift
  echo "campaign: $name" >&2
  "$loong" sim --quiet --json "$out/$name.json" ${CONFIG:+--config "$CONFIG"} "$@"
}
want() { [ -z "${ROWS:-}" ] || [[ " $ROWS " == *" $1 "* ]]; }

forest() {  # name, airframe, trials: each trial its own seed, start and goal on opposite sides
  local name=$1 af=$2 n=$3
  for ((i = 0; i < n; i++)); do
    # Golden-angle headings: opposite points 32 m from the centre of the 60 x 60 m forest.
    read -r sx sy < <(awk -v i="$i" 'BEGIN { a = i * 2.39996323; printf "%.2f %.2f\n", 32 * cos(a), 32 * sin(a) }')
    run "$name/trial_$i" --world "forest:seed=$(((seed - 1) * 100 + i + 1)),size=60x60,height=4.5-5" \
      --start "$sx,$sy,1.5" --goal "$(awk -v x="$sx" 'BEGIN{printf "%.2f", -x}'),$(awk -v y="$sy" 'BEGIN{printf "%.2f", -y}'),1.5" \
      --reference frontend --airframe "$af" --lidar "$sensor" --time-limit 30 || true
  done
}

for sensor in $sensors; do
  s="$out/$sensor"
  mkdir -p "$s"
  if want empty; then
    run "$sensor/empty_frontend" --world empty --start 0,-50,1.5 --goal 0,50,1.5 --reference frontend --lidar "$sensor"
    run "$sensor/empty_straight" --world empty --start 0,-50,1.5 --goal 0,50,1.5 --lidar "$sensor"
  fi
  if want empty_unseen; then  # other heights, directions and a climb: front end vs straight each
    mkdir -p "$s/empty_unseen"
    i=0
    for m in "0,-50,2.0 0,50,2.0" "-35,-35,2.5 35,35,2.5" "50,0,1.3 -50,0,3.0" "20,45,1.8 -20,-45,1.2"; do
      read -r a b <<<"$m"
      run "$sensor/empty_unseen/frontend_$i" --world empty --start "$a" --goal "$b" --reference frontend --lidar "$sensor"
      run "$sensor/empty_unseen/straight_$i" --world empty --start "$a" --goal "$b" --lidar "$sensor"
      i=$((i + 1))
    done
  fi
  want super_fmax33 && run "$sensor/super_fmax33" --world "map:$map" --start 0,-50,1.5 --goal 0,50,1.5 \
    --reference frontend --trials "$trials" --seed "$seed" --time-limit 20 --lidar "$sensor"
  want super_fmax25 && run "$sensor/super_fmax25" --world "map:$map" --start 0,-50,1.5 --goal 0,50,1.5 \
    --reference frontend --trials "$trials" --seed "$seed" --time-limit 20 --lidar "$sensor" \
    --airframe airframes/fmax25.yaml
  mkdir -p "$s/forest_high_speed" "$s/forest_dense"
  want forest_high_speed && forest "$sensor/forest_high_speed" "$out/airframes/v25.yaml" "$trials"
  want forest_dense && forest "$sensor/forest_dense" "$out/airframes/v8.yaml" "$trials"
  want time_critical && run "$sensor/time_critical" --world time-critical:seed="$seed" --start 0,-58,1.5 \
    --goal 0,58,1.5 --reference frontend --trials "$trials" --seed "$seed" --time-limit 20 --lidar "$sensor"
done
python3 scripts/campaign_table.py "$out" $sensors | tee "$out/summary.md"
