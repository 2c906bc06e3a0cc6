#!/usr/bin/env bash
# The main job: installs, builds, then runs the closing-and-reopening scenario in the built-in
# simulator with DGap+, writes out/closing_reopening.gif and prints the trial's metrics.
# Extra arguments go to `python3 -m dynamic_gap run closing_reopening` (e.g. --robot diffdrive).
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
bash "$REPO_ROOT/scripts/build.sh"
cd "$REPO_ROOT"
set +u  # catkin's setup scripts read unset variables
. install/setup.sh
set -u
python3 -m dynamic_gap run closing_reopening --gif out/closing_reopening.gif "$@"
