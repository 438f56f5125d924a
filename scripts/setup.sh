#!/usr/bin/env bash
# Installs what graspkit needs from Debian 12's packages, builds it (Release, in build/) and runs the main job on
# a bundled example: `graspkit plan` of a scanned bleach bottle on a table with the Barrett hand, written as a page
# (build/plan.html) that opens in a browser. Run as root or with sudo available.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make ccache libcgal-dev libgmp-dev libmpfr-dev libboost-dev libeigen3-dev libnlopt-cxx-dev
          libassimp-dev libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libqhull-dev
          liburdfdom-dev libmujoco-dev libhdf5-dev pkg-config pybind11-dev python3-dev python3-numpy python3-pytest
          python3-distributed python3-h5py python3-pil parallel chromium)
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
needed=()
for p in "${packages[@]}"; do installed "$p" || needed+=("$p"); done
if [ ${#needed[@]} -gt 0 ]; then
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${needed[@]}"
fi

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DGRASPKIT_WERROR=ON  # the flags of scripts/test.sh: one build
cmake --build build -j"$(nproc)" --target graspkit_cli  # what the main job needs; the test command builds the rest
# The main job: grasps of a scanned bleach bottle on a table with the Barrett hand, and a page to look at them.
build/cli/graspkit plan tests/data/ycb_021_bleach_cleanser.obj --hand barrett --env tests/data/table.off --count 10 \
  --scene build/plan.html
echo "The plan's page: $PWD/build/plan.html (open it in a browser)"
