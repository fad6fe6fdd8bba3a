#!/usr/bin/env bash
# Installs the Debian 12 packages porca needs, if any is missing. Idempotent; needs root (or sudo).
set -euo pipefail
packages=(cmake g++ make libeigen3-dev libbox2d-dev nlohmann-json3-dev libcli11-dev libgtest-dev
          librsvg2-bin
          libopenmpi-dev openmpi-bin                # porca bench --mpi (found by CMake when present)
          clang libclang-rt-14-dev libomp-dev       # the fuzz targets and the ThreadSanitizer build
          chromium ffmpeg                           # porca replay --video, the replay browser test
          pybind11-dev python3-dev python3-numpy    # the Python module (python/, docs/PYTHON.md)
          python3-pytest python3-matplotlib)        # its tests; examples/python plots
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
