#!/usr/bin/env bash
# Builds the project and its tests with gcc's sanitizers, each kind in its own folder, and runs the
# tests there; a sanitizer report fails the test that made it.
#   scripts/sanitize.sh address [--bounded] [ctest arguments]
#       AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/): every test of scripts/test.sh.
#   scripts/sanitize.sh thread [--bounded] [ctest arguments]
#       ThreadSanitizer (build-tsan/, the unit tests only): the tests of the parallel code (prediction,
#       nearest neighbours, the runner, shards and locks, training, pairs, agglomeration, synthesis,
#       rendering, the evaluation), with the suppressions of tests/tsan.supp (inside Embree, TBB and OpenVDB).
# --bounded leaves out the tests that take longest under the sanitizer (runs of the whole pipeline
# over and over: sharding, SLURM, kills, every shipped pair; listed below), so that CI (.ci/run) stays
# within its time: the rest take about 10 minutes here. Without it the whole set runs (about an hour
# and a half for address here: the sanitized code runs 4-5 times slower).
# Set-up first (scripts/setup.sh: the packages, gcc-12's sanitizer runtimes among them, and the
# Release build). ccache keys on paths relative to the checkout (CCACHE_BASEDIR), so another clone
# reuses the objects.
set -euo pipefail
cd "$(dirname "$0")/.."
kind="${1:-}"
shift || true
bounded=false
if [ "${1:-}" = --bounded ]; then
  bounded=true
  shift
fi
case "$kind" in
  address) out=build-asan sanitize=address,undefined targets=() ;;
  thread) out=build-tsan sanitize=thread targets=(--target unit_tests) ;;
  *) echo "usage: scripts/sanitize.sh address|thread [--bounded] [ctest arguments]" >&2; exit 1 ;;
esac
scripts/setup.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
if [ ! -f "$out/CMakeCache.txt" ]; then
  cmake -S . -B "$out" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
    -DAFF_SANITIZE="$sanitize" -DAFF_BUILD_BENCHMARKS=OFF >"/tmp/affordance-$kind-configure.log" 2>&1 ||
    { cat "/tmp/affordance-$kind-configure.log" >&2; exit 1; }
fi
cmake --build "$out" -j "${JOBS:-$(nproc)}" "${targets[@]}" >"/tmp/affordance-$kind-build.log" 2>&1 ||
  { grep -E "error" -A3 "/tmp/affordance-$kind-build.log" | head -40 >&2; echo "sanitize: build failed" >&2; exit 1; }
# ASan and UBSan stop at the first report with a stack (UBSan is built without recovery); leaks are
# reported at exit. TSan stops at the first race.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/tsan.supp"
cd "$out"
select=()
if [ "$kind" = thread ]; then
  select=(-R '^(Predictor|Refine|CorruptDescriptor|TestVectorSearch|NearestNeighbourIndex|DelaunayWalk|Runner|Shards|RunLock|Progress|InteractionTensor|Focus|Agglomeration|Renderer|PredictStageTest|PairPoses|Synthesize|EvaluateStageTest)\.')
fi
if $bounded; then
  # Seconds in the Release build here: slurm_array 325, shards_local 230, kill_resume 162, demo 149,
  # the PairPoses tests 190 together, PredictStageTest's 98, the library's 20, EvaluateStageTest's 15;
  # the demo's stages are each tested on their own, and cli runs every stage on small configs.
  # report_html and scannet_config read the demo's output (the demo_output fixture), so they go with the demo: ctest
  # does not run a fixture's set-up that -E leaves out, and the test would find no report.
  select+=(-E '^(slurm_array|shards_local|kill_resume|demo|report_html|scannet_config|PairPoses\..*|PredictStageTest\.(SameBytes|AllScores|MoreTestPoints|MissingCellSize|RefinedNearMisses).*|ObjectLibrary\.EveryObject.*|RealModels\..*|EvaluateStageTest\.(AnUnmerged|JudgesAt).*|Synthesize\.(LibraryObjects|Shards|SameSeed|ScansHave).*)$')
fi
ctest --output-on-failure -j "${JOBS:-$(nproc)}" "${select[@]}" "$@"
