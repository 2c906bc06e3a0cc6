#!/usr/bin/env bash
# The main job: installs, builds, then runs the perception pipeline over synthetic scans of
# moving discs and walls, printing gaps, ungaps and tracked velocities per frame and saving
# a PNG of the last frame under out/. Extra arguments go to `python3 -m dynamic_gap perception`.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
bash "$REPO_ROOT/scripts/build.sh"
cd "$REPO_ROOT"
set +u  # catkin's setup scripts read unset variables
. install/setup.sh
set -u
python3 -m dynamic_gap perception "$@"
