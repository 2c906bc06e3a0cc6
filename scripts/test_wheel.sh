#!/usr/bin/env bash
# The pip package as a user without ROS gets it: builds the wheel (`pip wheel .`) in a
# throw-away venv on Debian's python3 (build and run dependencies from PyPI), installs it with
# its test extra, and runs the pytest suite's ROS-free tests (`-m "not ros"`, conftest.py)
# against the installed wheel, not the source tree: from an empty directory, with no ROS, no
# workspace and no PYTHONPATH in the environment, and conftest.py stops the run unless
# dynamic_gap is imported from the venv. Writes $OUT/pytest-wheel.xml; prints the durations.
#   WHEEL_TEST_DIR=... (default build/wheel_test)   WHEEL_PYTEST_ARGS="test/python/test_scan.py"
#   WHEEL_JOBS=2 (compile jobs)
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$REPO_ROOT"
OUT="${WHEEL_TEST_DIR:-$REPO_ROOT/build/wheel_test}"
start=$(date +%s)

# What a machine without ROS has: none of the workspace's or ROS's variables (a caller may
# have sourced install/setup.sh), Debian's python3 and the system tools on PATH.
unset_args=()
while IFS= read -r var; do unset_args+=(-u "$var"); done < <(
  compgen -e | grep -E '^(ROS_|ROSLISP_|CATKIN_|COLCON_|AMENT_)|^(PYTHONPATH|PYTHONHOME|CMAKE_PREFIX_PATH|LD_LIBRARY_PATH|PKG_CONFIG_PATH|VIRTUAL_ENV)$' || true)
clean=(env "${unset_args[@]}" PATH=/usr/bin:/bin CMAKE_BUILD_PARALLEL_LEVEL="${WHEEL_JOBS:-2}")
if command -v ccache > /dev/null; then
  clean+=(CMAKE_ARGS="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache" CCACHE_BASEDIR="${CCACHE_BASEDIR:-$REPO_ROOT}")
fi

rm -rf "$OUT"
mkdir -p "$OUT/wheelhouse" "$OUT/run"
"${clean[@]}" /usr/bin/python3 -m venv "$OUT/venv"
py="$OUT/venv/bin/python"

echo "== wheel: pip wheel . (isolated build: scikit-build-core, pybind11, cmeel-eigen from PyPI) =="
t0=$(date +%s)
if ! "${clean[@]}" "$py" -m pip wheel -v --no-deps -w "$OUT/wheelhouse" "$REPO_ROOT" > "$OUT/build.log" 2>&1; then
  tail -n 60 "$OUT/build.log"
  echo "test_wheel: the wheel did not build (log: $OUT/build.log)" >&2
  exit 1
fi
build_s=$(( $(date +%s) - t0 ))
wheels=("$OUT"/wheelhouse/dynamic_gap-*.whl)
[ ${#wheels[@]} -eq 1 ] && [ -f "${wheels[0]}" ] || { echo "test_wheel: expected one wheel, got: ${wheels[*]}" >&2; exit 1; }
grep -o 'dynamic_gap: Eigen .*' "$OUT/build.log" | head -n 1 || true

t0=$(date +%s)
"${clean[@]}" "$py" -m pip install -q "${wheels[0]}[test]" > "$OUT/install.log" 2>&1 \
  || { cat "$OUT/install.log"; echo "test_wheel: installing ${wheels[0]} failed" >&2; exit 1; }
install_s=$(( $(date +%s) - t0 ))

# The package and its core must be the venv's (the run directory has no python/ in it).
cd "$OUT/run"
where=$("${clean[@]}" "$py" -c "import dynamic_gap, dynamic_gap._core as c; print(dynamic_gap.__file__); print(c.__file__)")
while IFS= read -r f; do
  case "$f" in "$OUT/venv/"*) ;; *) echo "test_wheel: imported $f, not the wheel installed in $OUT/venv" >&2; exit 1 ;; esac
done <<< "$where"
echo "$(basename "${wheels[0]}"): built in ${build_s} s, installed in ${install_s} s; $("${clean[@]}" "$py" -m dynamic_gap --version)"

echo "== wheel: ROS-free pytest against the installed wheel =="
t0=$(date +%s)
# Paths in WHEEL_PYTEST_ARGS are relative to the repository (pytest runs in $OUT/run).
targets=()
for a in ${WHEEL_PYTEST_ARGS:-test/python}; do
  case "$a" in -*|/*) targets+=("$a") ;; *) targets+=("$REPO_ROOT/$a") ;; esac
done
status=0
# The outcome floors (minutes of closed-loop trials) check behaviour, not packaging: the
# colcon pytest run has them. The `dask` tests need Dask distributed, an optional extra
# (dynamic-gap[dask]) that this venv - the wheel and its test extra only - does not have:
# deselected here, not skipped, and run by the colcon pytest run (install_deps.sh installs it).
"${clean[@]}" DYNAMIC_GAP_REQUIRE_INSTALLED_IN="$OUT/venv" "$py" -m pytest -q -p no:cacheprovider -m "not ros and not dask" -rs \
  --ignore="$REPO_ROOT/test/python/test_outcome_floors.py" \
  --junitxml="$OUT/pytest-wheel.xml" "${targets[@]}" > "$OUT/pytest.log" 2>&1 || status=$?
if [ "$status" -ne 0 ]; then
  tail -n 80 "$OUT/pytest.log"
  echo "test_wheel: pytest failed against the wheel (exit $status, log: $OUT/pytest.log)" >&2
  exit 1
fi
echo "test_wheel: pytest $(tail -n 1 "$OUT/pytest.log" | tr -d '=') ($(( $(date +%s) - t0 )) s); whole step $(( $(date +%s) - start )) s"
