#!/usr/bin/env bash
# Installs the Debian packages that ship real CAD models (Sweet Home 3D's furniture catalogue, the
# MuJoCo samples) and extracts the models that configs/objects/*.yaml and configs/furniture/*.yaml
# list under `real:` into .cache/models/<archive>/ (never committed), where assets.objects' default
# `source: auto` (and `source: real`) finds them. scripts/setup.sh runs it.
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(sweethome3d-furniture libmujoco-samples unzip)
# shellcheck source=lib/packages.sh
. scripts/lib/packages.sh
install_missing "${packages[@]}"
cache=.cache/models
count=0
for yaml in configs/objects/*.yaml configs/furniture/*.yaml; do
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
