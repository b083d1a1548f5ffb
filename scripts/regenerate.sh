#!/usr/bin/env bash
# Rewrites the checked-in generated solvers (generated/<name>/) with a built `loong`
# (default: build/release/cli/loong; pass another path as $1). Same as the `regenerate` target.
set -euo pipefail
cd "$(dirname "$0")/.."
LOONG=${1:-build/release/cli/loong}
"$LOONG" generate --airframe airframes/default.yaml --out generated/loong_default >/dev/null
"$LOONG" generate --airframe airframes/racer_5inch.yaml --out generated/racer_5inch >/dev/null
echo "regenerated generated/loong_default and generated/racer_5inch with $LOONG"
