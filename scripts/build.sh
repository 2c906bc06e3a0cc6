#!/usr/bin/env bash
# Installs the Debian packages (scripts/install_deps.sh) and builds the package with colcon
# from the repository root (build/, install/, log/ are created there).
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
bash "$REPO_ROOT/scripts/install_deps.sh"
cd "$REPO_ROOT"
colcon build --cmake-args -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3
