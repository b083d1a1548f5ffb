#!/usr/bin/env bash
# Builds one FCU parser fuzz target with clang's libFuzzer (+ ASan/UBSan) and runs it for a
# bounded number of inputs from a seed corpus of valid frames. Exit 77 (ctest: skipped) when
# clang++ or its fuzzer runtime is missing; any crash, leak, sanitizer report or timeout fails
# (exit 1: libFuzzer's own default error code is 77, the skip code).
# Usage: run_fuzz.sh msp|mavlink SOURCE_DIR BUILD_DIR [RUNS]
set -euo pipefail
target=$1 src=$2 out=$3/fuzz runs=${4:-200000}
cxx=$(command -v clang++ || true)
if [ -z "$cxx" ]; then echo "clang++ not found: fuzz target $target skipped"; exit 77; fi
mkdir -p "$out"
probe="$out/probe.cpp"
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' > "$probe"
if ! "$cxx" -fsanitize=fuzzer "$probe" -o "$out/probe" 2> "$out/probe.log"; then
  echo "clang++ has no libFuzzer runtime (libclang-rt-*-dev): fuzz target $target skipped"
  exit 77
fi
fcu="$src/runtime/fcu"
case $target in
  msp) sources=("$fcu/msp_frame.cpp" "$fcu/msp_messages.cpp") ;;
  mavlink) sources=("$fcu/mavlink_frame.cpp" "$fcu/mavlink_messages.cpp") ;;
  *) echo "unknown target $target" >&2; exit 2 ;;
esac
bin="$out/${target}_parser_fuzz"
"$cxx" -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -I "$src/runtime" "$src/tests/fcu/fuzz/${target}_parser_fuzz.cpp" "${sources[@]}" -o "$bin"
corpus="$out/${target}_corpus"
mkdir -p "$corpus"
# Seeds: valid frames (hand-assembled, checked by fcu_test), so mutations start inside the
# frame grammar instead of having to find '$M' or 0xFD by chance.
seed() { printf "$(echo "$2" | sed 's/../\\x&/g')" > "$corpus/$1"; }  # name, hex
if [ "$target" = msp ]; then  # two leading bytes: the target's payload limit and abandon()
  seed api_request 0000244d3c000101
  seed api_reply 0500244d3e030100012d2e
  seed v2_request 400024583c000100000045
  seed error 4000244d2100d6d6
else
  seed heartbeat fd09000005010100000000000600020c810403a037
  seed command_long fd20000000ffbe4c00000000803f000000000000000000000000000000000000000000000000900101019e4e
fi
# New inputs go to a scratch folder emptied on each run, so every run starts from the same
# seeds with the same seed: the run is reproducible.
scratch="$out/${target}_scratch"
rm -rf "$scratch" && mkdir -p "$scratch"
"$bin" -runs="$runs" -max_total_time=20 -timeout=5 -max_len=2048 -seed=15 \
  -error_exitcode=1 -artifact_prefix="$out/${target}_" -print_final_stats=1 "$scratch" "$corpus" 2>&1 | tail -n 15
