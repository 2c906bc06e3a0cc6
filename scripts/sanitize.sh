#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer):
# builds the core, the Python bindings and the gtests with -DDYNAMIC_GAP_SANITIZE=ON into
# build_sanitize/ (never build/, so it does not clash with the normal build), then runs every
# gtest and the whole pytest suite. Python itself is not instrumented: the sanitizer runtimes
# are preloaded, and CPython's own never-freed objects are suppressed
# (scripts/sanitize_lsan.supp: allocations the interpreter binary made itself).
# -O1 -g1: the sanitizers' recommended optimisation, line tables for the reports, and a
# build about half as long as -O2 -g. Prints a one-line summary or fails.
#   SANITIZE_DIR=... (default build_sanitize)   SANITIZE_PYTEST_ARGS="-x test/python/test_scan.py"
#   SANITIZE_PYTEST_MARKS="" (run the dask tests too; default "not dask")
set -euo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/env.sh"
cd "$REPO_ROOT"
OUT="${SANITIZE_DIR:-$REPO_ROOT/build_sanitize}"
JOBS="${SANITIZE_JOBS:-2}"
start=$(date +%s)

echo "== sanitize: build (ASan + UBSan) into $OUT =="
mkdir -p "$OUT"
export MAKEFLAGS="-j$JOBS"
colcon --log-base "$OUT/log" build --build-base "$OUT/build" --install-base "$OUT/install" \
  --event-handlers console_cohesion- --parallel-workers 1 \
  --cmake-args -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  -DPYTHON_EXECUTABLE=/usr/bin/python3 -DDYNAMIC_GAP_SANITIZE=ON > "$OUT/build.log" 2>&1 || { tail -n 60 "$OUT/build.log"; exit 1; }
# catkin builds the gtests only with the `tests` target.
cmake --build "$OUT/build/dynamic_gap" --target tests -- -j"$JOBS" >> "$OUT/build.log" 2>&1 \
  || { tail -n 60 "$OUT/build.log"; exit 1; }

SUPP="$REPO_ROOT/scripts/sanitize_lsan.supp"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:strict_init_order=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
export LSAN_OPTIONS="suppressions=$SUPP:print_suppressions=0"

echo "== sanitize: gtests =="
# The core's gtests: one binary per test/cpp/test_*.cpp, every one of them must exist.
gtests=()
for src in test/cpp/test_*.cpp; do
  bin="$OUT/build/dynamic_gap/devel/lib/dynamic_gap/$(basename "$src" .cpp)"
  [ -x "$bin" ] || { echo "sanitize: gtest $bin was not built" >&2; exit 1; }
  gtests+=("$bin")
done
for t in "${gtests[@]}"; do
  log="$OUT/$(basename "$t").log"
  if ! "$t" --gtest_brief=1 > "$log" 2>&1; then
    cat "$log"
    echo "sanitize: FAILED in $(basename "$t")" >&2
    exit 1
  fi
done

echo "== sanitize: pytest =="
# The runtimes must be loaded before anything else in the (uninstrumented) interpreter.
PRELOAD="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
set +u
. "$OUT/install/setup.sh"
set -u
# The instrumented module must be the one imported (not a normal build earlier on the path).
core=$(LD_PRELOAD="$PRELOAD" ASAN_OPTIONS=detect_leaks=0 python3 -c "import dynamic_gap._core as c; print(c.__file__)")
case "$core" in "$OUT"/*) ;; *) echo "sanitize: imported $core, not the build in $OUT" >&2; exit 1 ;; esac
# ldd's output is captured first: `ldd | grep -q` under pipefail fails at random when grep
# exits at the first match and ldd dies of SIGPIPE (CI failed that way once).
deps=$(ldd "$core")
grep -q libasan <<< "$deps" || { echo "sanitize: $core is not linked with ASan:" >&2; echo "$deps" >&2; exit 1; }
log="$OUT/pytest.log"
# PYTHONMALLOC=malloc: Python objects on the heap LSan scans (pymalloc's mmap arenas are
# invisible to it, so everything they point to looked leaked); malloc_context_size=2: see
# sanitize_lsan.supp (rerun with a larger value to see more of a report's allocation stack).
export PYTHONMALLOC=malloc
export ASAN_OPTIONS="$ASAN_OPTIONS:malloc_context_size=${SANITIZE_PY_CONTEXT:-2}"
# Self-check: a leak that is not the interpreter's (1000 bytes malloc'ed through ctypes) must
# be reported, or the suppressions hide too much.
if LD_PRELOAD="$PRELOAD" python3 -c "import ctypes; ctypes.CDLL(None).malloc(1000)" > "$OUT/selfcheck.log" 2>&1 \
    || ! grep -q "Direct leak of 1000 byte" "$OUT/selfcheck.log"; then
  cat "$OUT/selfcheck.log"
  echo "sanitize: LeakSanitizer did not report a deliberate leak in Python" >&2
  exit 1
fi
# The outcome floors (closed-loop trials, minutes in a plain build) test the planner's
# behaviour, which the plain build's pytest run covers; here they would take ten times longer.
# The `dask` tests (SANITIZE_PYTEST_MARKS, default "not dask") start LocalCluster worker
# interpreters that inherit the preloaded runtimes: four trivial tasks took 76 s so and the
# workers outlived the nanny's shutdown timeout; the trials they run are the local backend's,
# which this run covers; the plain build's pytest run has the dask tests.
# shellcheck disable=SC2086
if ! LD_PRELOAD="$PRELOAD" python3 -m pytest -q -p no:cacheprovider -m "${SANITIZE_PYTEST_MARKS-not dask}" \
    ${SANITIZE_PYTEST_ARGS:-test/python --ignore=test/python/test_outcome_floors.py} \
    > "$log" 2>&1; then
  tail -n 80 "$log"
  echo "sanitize: FAILED in pytest (log: $log)" >&2
  exit 1
fi
if grep -q "ERROR: AddressSanitizer\|runtime error:\|ERROR: LeakSanitizer" "$log"; then
  grep -n -A30 "ERROR: AddressSanitizer\|runtime error:\|ERROR: LeakSanitizer" "$log" | head -n 80
  echo "sanitize: a sanitizer report in pytest's output (log: $log)" >&2
  exit 1
fi
summary=$(tail -n 1 "$log")
echo "sanitize: ${#gtests[@]} gtest binaries passed, pytest: $summary; no ASan/UBSan/LSan report ($(( $(date +%s) - start )) s)"
