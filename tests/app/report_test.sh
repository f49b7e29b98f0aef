#!/usr/bin/env bash
# The demo's report as a reader sees it: report.html exists, every file it refers to exists and is
# not empty, and a headless Chromium (Debian's chromium; setup.sh installs it) loads every image (the
# page marks <body data-images="ok"> when none is broken) and shows a page that is not blank.
# Usage: report_test.sh RUN_FOLDER. Exit 77 (skipped) when Chromium is missing.
set -euo pipefail
run="$1"
report="$run/report"
html="$report/report.html"
fail() { echo "report_test: $*" >&2; exit 1; }
[ -s "$html" ] || fail "$html is missing or empty"
refs=$(grep -o "\(src\|href\)='[^']*'" "$html" | sed "s/^[a-z]*='//; s/'\$//" | grep -v '^http' || true)
[ -n "$refs" ] || fail "$html refers to no file"
count=0
while IFS= read -r ref; do
  [ -s "$report/$ref" ] || fail "$html refers to $ref, which is missing or empty"
  count=$((count + 1))
done <<< "$refs"
echo "report_test: $count referenced files present"
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "report_test: SKIPPED the browser check: chromium is not installed (scripts/setup.sh installs it)"
  exit 77
fi
url="file://$(cd "$report" && pwd)/report.html"
flags=(--headless --no-sandbox --disable-gpu --hide-scrollbars --virtual-time-budget=10000)
dom=$(timeout 120 "$browser" "${flags[@]}" --dump-dom "$url" 2>/dev/null) || fail "chromium could not load $url"
state=$(grep -o 'data-images="[^"]*"' <<< "$dom" || true)
[ "$state" = 'data-images="ok"' ] || fail "chromium: images did not all load ($state)"
shot=$(mktemp -d)
trap 'rm -rf "$shot"' EXIT
timeout 120 "$browser" "${flags[@]}" --window-size=1200,2400 --screenshot="$shot/page.png" "$url" >/dev/null 2>&1 ||
  fail "chromium could not take a screenshot of $url"
[ -s "$shot/page.png" ] || fail "chromium wrote no screenshot"
# A blank page (or one of broken-image icons on white) has almost no spread in its pixel values.
spread=$(oiiotool "$shot/page.png" --printstats 2>/dev/null | awk '/StdDev/ {print int($3)}')
[ "${spread:-0}" -ge 15 ] || fail "the screenshot is nearly blank (pixel standard deviation ${spread:-0} of 255)"
echo "report_test: chromium loaded every image; screenshot pixel standard deviation $spread of 255"
