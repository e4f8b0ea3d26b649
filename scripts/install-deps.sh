#!/usr/bin/env bash
# Installs the Debian packages Lucent needs, only those that are missing.
# Idempotent: when everything is present it returns in well under a second.
# Uses apt-get as root, or sudo when that works without a password; otherwise
# prints the exact command to run and exits non-zero.
set -euo pipefail

packages=(
  cmake g++ make ccache pkg-config
  libembree-dev libtbb-dev libglm-dev libpng-dev
  libopenimageio-dev openimageio-tools
  libtinygltf-dev nlohmann-json3-dev libgtest-dev
  povray povray-includes povray-examples
  blender python3-numpy
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "install-deps: missing Debian packages: ${missing[*]}"
cmd=(apt-get install -y --no-install-recommends "${missing[@]}")
if [[ $(id -u) -eq 0 ]]; then
  runner=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
  runner=(sudo)
else
  echo "install-deps: not root and sudo needs a password. Run this, then retry:" >&2
  echo "  sudo apt-get update && sudo ${cmd[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${runner[@]}" apt-get update -qq
"${runner[@]}" "${cmd[@]}"
