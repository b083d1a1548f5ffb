#!/usr/bin/env bash
# Installs loong's Debian build and test dependencies; idempotent: apt-get runs only when a
# package is missing, so a second run costs a dpkg query and nothing else.
set -euo pipefail
pkgs=(build-essential cmake pkg-config ccache
      libeigen3-dev libsundials-dev coinor-libipopt-dev libsuitesparse-dev
      libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libnanoflann-dev
      libgtest-dev libgmock-dev googletest libbenchmark-dev)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
