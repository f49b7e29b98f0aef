#!/usr/bin/env bash
# Installs the Debian packages that ship real CAD models (Sweet Home 3D's furniture catalogue, the
# MuJoCo samples) and extracts the models that configs/objects/*.yaml list under `real:` into
# .cache/models/<archive>/ (never committed). Then `source: real` or `source: auto` in an
# assets.objects stage uses them:
#   scripts/fetch-models.sh && scripts/run.sh configs/demo.yaml --set stages.objects.options.source=auto
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(sweethome3d-furniture libmujoco-samples unzip)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "fetch-models: installing ${missing[*]}"
  sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q >/dev/null
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >/tmp/affordance-models-apt.log 2>&1 || {
    tail -20 /tmp/affordance-models-apt.log >&2
    exit 1
  }
fi
cache=.cache/models
count=0
for yaml in configs/objects/*.yaml; do
  archive=$(sed -n 's/^  archive: //p' "$yaml")
  path=$(sed -n 's/^  path: //p' "$yaml")
  [ -n "$archive" ] || continue
  if [ ! -f "$archive" ]; then
    echo "fetch-models: $yaml: archive $archive is missing" >&2
    exit 1
  fi
  dest="$cache/$(basename "$archive" .sh3f)"
  mkdir -p "$dest"
  # The model's folder: the OBJ with its materials and licence file.
  unzip -q -o "$archive" "$(dirname "$path")/*" -d "$dest"
  count=$((count + 1))
done
echo "fetch-models: $count archived models extracted into $cache"
