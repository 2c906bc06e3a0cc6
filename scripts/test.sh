#!/usr/bin/env bash
# Every test: installs, builds, checks the core is ROS-free, builds and runs the core's
# gtests with plain CMake (no catkin, as a user without ROS would), the pip wheel in a venv
# with the ROS-free pytest tests against it, then `colcon test` (gtest + pytest through
# catkin) and a summary that fails when any suite ran no test.
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$REPO_ROOT"

bash scripts/check_core_is_ros_free.sh
bash scripts/build.sh

echo "== core alone: plain CMake + ctest =="
cmake -S cpp -B build/core_standalone -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build/core_standalone -j"$(nproc)"
log=build/core_standalone/ctest.log
if ! ctest --test-dir build/core_standalone --output-on-failure -j"$(nproc)" > "$log" 2>&1; then
  cat "$log"
  exit 1
fi
tail -n 3 "$log"

echo "== sanitizers: ASan + UBSan build, every gtest and the pytest suite =="
bash scripts/sanitize.sh  # prints its summary; any error, leak or failure fails here

echo "== pip wheel: built in a venv, ROS-free pytest against the installed wheel =="
bash scripts/test_wheel.sh  # prints its durations; a build, install or test failure fails here

echo "== colcon test =="
rm -rf build/dynamic_gap/test_results  # results of tests that no longer exist must not count
colcon test --event-handlers console_cohesion+ --return-code-on-test-failure || true
# The wheel's run is summarised with the others, as its own pytest-wheel.xml.
cp build/wheel_test/pytest-wheel.xml build/dynamic_gap/test_results/dynamic_gap/
python3 scripts/summarize_tests.py build/dynamic_gap/test_results/dynamic_gap
