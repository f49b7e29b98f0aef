#!/usr/bin/env bash
# configs/scannet.yaml as a user with ScanNet on disk runs it: the demo's two synthetic scenes copied
# into a root laid out as ScanNet's (scene folders with the _vh_clean_2 mesh and the .txt, no ground
# truth), the root given on the command line, five of the pairs (the demo's, to keep it short) at the
# demo's threshold (0.5: at 0.7 these two small rooms give one match), which the evaluation takes
# from the predictions. It
# must refuse to start without a root, saying how to give one, then run every stage: predictions of
# both runs for both scenes, the oracle's verdicts with no ground truth, the assignment, renders,
# the audit and a report whose every referenced file exists.
#   tests/app/scannet_config_test.sh BUILD/bin/run_pipeline SOURCE_DIR DEMO_RUN_FOLDER
set -euo pipefail
bin=$(realpath "$1")
src=$(realpath "$2")
demo=$(realpath "$3")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "scannet_config_test: $*" >&2; exit 1; }
source "$src/tests/lib/shard_checks.sh"

# Without a root: a config error naming the option and how to set it, exit status 1, nothing written.
set +e
"$bin" "$src/configs/scannet.yaml" --set run.output="$work/none" >"$work/noroot.txt" 2>&1
status=$?
set -e
[ "$status" = 1 ] || { cat "$work/noroot.txt"; fail "without a root: exit $status, expected 1"; }
grep -qF "options.root: required when the stage has no input" "$work/noroot.txt" || fail "without a root: no message naming options.root"
grep -qF -- "--set stages.read.options.root=FOLDER" "$work/noroot.txt" || fail "without a root: the message does not say how to give one"
[ ! -e "$work/none" ] || fail "without a root: the output folder was created"
echo "ok: without a root, exit 1 and: $(grep -o 'options.root: .*' "$work/noroot.txt")"

# A ScanNet-layout root: the scene folders, their meshes and .txt files only.
root="$work/scans"
scenes=()
for folder in "$demo"/scenes/scene*_*; do
  name=$(basename "$folder")
  mkdir -p "$root/$name"
  cp "$folder/${name}_vh_clean_2.ply" "$folder/$name.txt" "$root/$name/"
  scenes+=("$name")
done
[ "${#scenes[@]}" -ge 2 ] || fail "the demo run $demo has fewer than two scenes"

out="$work/out"
cd "$src"  # the config's relative paths (configs/objects, configs/affordances) start there, as for a user
"$bin" "$src/configs/scannet.yaml" --set run.output="$out" --set stages.read.options.root="$root" \
  --set 'stages.pairs.options.pairs=[Place-mug, Fill-glass, Hang-coat-hanger, Sit-human-sitting, Ride-human-riding]' \
  --set stages.predict.options.threshold=0.5 --set stages.single.options.threshold=0.5 >"$work/run.txt" 2>&1 ||
  { tail -30 "$work/run.txt"; fail "the run failed"; }
for name in "${scenes[@]}"; do
  grep -q "$name.*ground truth: none" "$out/run.log" || fail "$name: the log does not say it has no ground truth"
  for run in predict single; do
    head -1 "$out/$run/$name.csv" | grep -q '^scene,test_point,point_index' || fail "$run/$name.csv is missing or has no header"
  done
  [ -s "$out/evaluate/oracle/predict/$name.csv" ] || fail "no oracle verdicts for $name"
  [ -s "$out/assign/${name}_assigned.csv" ] || fail "no assignment for $name"
  [ -s "$out/render/${name}_overview.png" ] || fail "no overview render of $name"
done
matches=$(cat "$out"/predict/scene*.csv | grep -vc '^scene,' || true)
judged=$(cat "$out"/evaluate/oracle/predict/scene*.csv | grep -vc '^scene,' || true)
[ "$matches" -ge 5 ] || fail "only $matches matches in the two rooms at 0.5 (the demo's run has dozens)"
[ "$judged" = "$matches" ] || fail "the oracle judged $judged predictions of $matches"
places=$(field "$out/evaluate/summary.json" "len(r['runs']['predict']['surface_recall']) + len(r['runs']['predict']['by_model'])")
[ "$places" = 0 ] || fail "the evaluation counts afforded places that no ground truth gave"
scored=$(field "$out/evaluate/summary.json" "r['scenes']")
[ "$scored" = "${#scenes[@]}" ] || fail "the evaluation covers $scored scenes, expected ${#scenes[@]}"
[ -s "$out/report/report.html" ] || fail "no report.html"
while IFS= read -r ref; do
  [ -s "$out/report/$ref" ] || fail "report.html refers to $ref, which is missing or empty"
done < <(grep -o "\(src\|href\)='[^']*'" "$out/report/report.html" | sed "s/^[a-z]*='//; s/'\$//" | grep -v '^http')
echo "ok: ${#scenes[@]} ScanNet-layout scenes without ground truth: $matches matches judged, predictions, baseline, verdicts, assignment, renders, report"
