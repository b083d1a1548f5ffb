#!/usr/bin/env bash
# Installs the pinned npm MAVLink oracle (package-lock.json) into DEST, once: a second call
# finds node_modules and returns. Serialised with flock, since ctest may start several oracle
# tests at once. Usage: install.sh DEST
set -euo pipefail
dest=$1
src=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$dest"
exec 9>"$dest/.install.lock"
flock 9
cp "$src/package.json" "$src/package-lock.json" "$src/mavlink_oracle.js" "$dest/"
if [ ! -f "$dest/node_modules/node-mavlink/package.json" ]; then
  (cd "$dest" && npm ci --no-audit --no-fund --loglevel=error > "$dest/npm-ci.log" 2>&1) || {
    echo "npm ci failed in $dest; last lines of $dest/npm-ci.log:" >&2
    tail -n 20 "$dest/npm-ci.log" >&2
    exit 1
  }
fi
