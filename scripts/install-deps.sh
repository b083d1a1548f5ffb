#!/usr/bin/env bash
# Installs loong's Debian build and test dependencies; idempotent: apt-get runs only when a
# package is missing, so a second run costs a dpkg query and nothing else.
set -euo pipefail
pkgs=(build-essential cmake pkg-config ccache
      libeigen3-dev libsundials-dev coinor-libipopt-dev libsuitesparse-dev
      libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libnanoflann-dev
      libgtest-dev libgmock-dev googletest libbenchmark-dev
      parallel  # GNU parallel: the campaign ctest distributes its trials with it too
      clang libclang-rt-14-dev)  # clang + libFuzzer: the fuzz build (tests/fuzz)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  # The package manager's output goes to a log file (hundreds of lines on a fresh machine);
  # the terminal gets one line per step, and the log's tail if a step fails.
  mkdir -p build
  log=build/install-deps.log
  : > "$log"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  step() {  # description, command...
    local what=$1; shift
    echo "install-deps: $what (log: $log)"
    if ! "$@" >> "$log" 2>&1; then
      echo "install-deps: failed: $what; last lines of $log:" >&2
      tail -n 30 "$log" >&2
      exit 1
    fi
  }
  step "apt-get update" $SUDO apt-get update -qq
  step "installing ${#missing[@]} packages: ${missing[*]}" \
    env DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
fi
