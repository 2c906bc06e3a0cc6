# Sourced by the scripts: Debian's Python first (catkin and rospy live there; a pyenv or
# venv python3 earlier on PATH breaks catkin), and the workspace at the repository root.
export PATH=/usr/bin:/bin:$PATH
export PYTHON_EXECUTABLE=/usr/bin/python3
REPO_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export REPO_ROOT
