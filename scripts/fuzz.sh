#!/usr/bin/env bash
# Builds the libFuzzer harnesses of the readers (tests/fuzz: PLY, ScanNet .txt, config, descriptor,
# agglomerated descriptor, predictions CSV) with clang-14, AddressSanitizer and UndefinedBehavior-
# Sanitizer into build-fuzz/, replays every regression input (tests/fuzz/regressions/<harness>/),
# then fuzzes each harness for SECONDS (default 30) from its seed corpus (tests/fuzz/corpus/<harness>/
# and the binary seeds make_seeds writes). A crash, a sanitizer report, a leak, an input that takes
# more than 10 s or 2 GB fails the run (exit 1) and is kept in build-fuzz/findings/<harness>/: once
# fixed, add it to tests/fuzz/regressions/<harness>/. Exit 77 when clang's fuzzer runtime cannot be
# installed here.
#   scripts/fuzz.sh [SECONDS]
set -uo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
[[ $seconds =~ ^[0-9]+$ ]] || { echo "fuzz: SECONDS: '$seconds' is not a whole number" >&2; exit 1; }
# shellcheck source=lib/packages.sh
. scripts/lib/packages.sh
install_missing clang-14 libclang-rt-14-dev cmake ninja-build ccache libeigen3-dev libyaml-cpp-dev libxxhash-dev \
  pkg-config || { echo "SKIPPED: fuzz: cannot install clang-14 and libclang-rt-14-dev"; exit 77; }
out=build-fuzz
if [ ! -f "$out/CMakeCache.txt" ]; then
  cmake -S tests/fuzz -B "$out" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
    >/tmp/affordance-fuzz-configure.log 2>&1 || { cat /tmp/affordance-fuzz-configure.log >&2; exit 1; }
fi
cmake --build "$out" -j "${JOBS:-$(nproc)}" >/tmp/affordance-fuzz-build.log 2>&1 ||
  { grep -E "error" -A3 /tmp/affordance-fuzz-build.log | head -40 >&2; echo "fuzz: build failed" >&2; exit 1; }
rm -rf "$out/seeds" && "$out/make_seeds" "$out/seeds" || { echo "fuzz: make_seeds failed" >&2; exit 1; }

status=0
for h in ply scannet_txt config descriptor agglomerated predictions_csv; do
  bin=$out/${h}_fuzz
  findings=$out/findings/$h
  mkdir -p "$findings"
  # Every input that once failed, replayed as it is.
  if compgen -G "tests/fuzz/regressions/$h/*" >/dev/null; then
    if ! "$bin" -timeout=10 -rss_limit_mb=2048 tests/fuzz/regressions/"$h"/* >"$findings/regressions.log" 2>&1; then
      echo "fuzz: $h: a regression input fails again:"; tail -30 "$findings/regressions.log"; status=1
    fi
  fi
  corpus=$out/corpus/$h
  mkdir -p "$corpus"
  cp -f tests/fuzz/corpus/"$h"/* "$corpus"/ 2>/dev/null
  cp -f "$out/seeds/$h"/* "$corpus"/ 2>/dev/null
  # A fixed seed: the same commit fuzzes the same way in CI (FUZZ_SEED=0 draws one).
  if "$bin" -seed="${FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
      -artifact_prefix="$findings/" "$corpus" >"$findings/fuzz.log" 2>&1; then
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$findings/fuzz.log")
    echo "fuzz: $h: clean, ${runs:-?} inputs in ${seconds} s"
  else
    echo "fuzz: $h: FOUND A PROBLEM (input kept in $findings/):"; grep -E "ERROR|SUMMARY|Test unit written|timeout|panic" "$findings/fuzz.log" | head -20
    status=1
  fi
done
exit "$status"
