# Sourced by the set-up scripts: install_missing PACKAGE... installs, with apt-get, the Debian packages
# that are not installed yet (as root, or through sudo), quietly; it says which ones it installs.
install_missing() {
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -gt 0 ] || return 0
  echo "$(basename "$0"): installing ${#missing[@]} Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "$(basename "$0"): need root or sudo to install packages" >&2; return 1; }
    sudo=(sudo)
  fi
  local log
  log=$(mktemp -t affordance-apt.XXXXXX)
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get update -q >"$log" 2>&1 || { tail -20 "$log" >&2; return 1; }
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" >"$log" 2>&1 ||
    { tail -20 "$log" >&2; return 1; }
  rm -f "$log"
}
