"""scripts/summarize_tests.py: a suite registered with ctest but without a result fails the
run (a rostest that never started), and rostest's per-node rosunit files are not counted twice."""

import importlib.util
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
spec = importlib.util.spec_from_file_location("summarize_tests", ROOT / "scripts" / "summarize_tests.py")
summarize = importlib.util.module_from_spec(spec)
spec.loader.exec_module(summarize)


def suite(path, tests, failures=0, names=None):
    """A JUnit file; the last `failures` cases fail."""
    names = names or [f"t{i}" for i in range(tests)]
    cases = "".join(f'<testcase name="{n}">' + ("<failure>x</failure>" if i >= tests - failures else "")
                    + "</testcase>" for i, n in enumerate(names))
    path.write_text(f'<testsuite tests="{tests}" failures="{failures}" errors="0">{cases}</testsuite>')


def layout(tmp_path, registered):
    """build/<pkg>/CTestTestfile.cmake naming `registered`; results in build/<pkg>/test_results/<pkg>."""
    build = tmp_path / "build" / "pkg"
    results = build / "test_results" / "pkg"
    results.mkdir(parents=True)
    lines = [f'add_test(x "run_tests.py" "{results}/{name}" "--return-code")' for name in registered]
    (build / "CTestTestfile.cmake").write_text("\n".join(lines))
    return results


def test_registered_results_are_read_from_ctest_files(tmp_path):
    results = layout(tmp_path, ["gtest-a.xml", "pytest-python.xml", "rostest-test_ros_x.xml"])
    assert summarize.registered_results(results) == {"gtest-a.xml", "pytest-python.xml", "rostest-test_ros_x.xml"}


def test_a_registered_rostest_without_result_fails(tmp_path, capsys):
    results = layout(tmp_path, ["gtest-a.xml", "pytest-python.xml", "rostest-test_ros_x.xml"])
    suite(results / "gtest-a.xml", 3)
    suite(results / "pytest-python.xml", 5)
    assert summarize.main(str(results)) == 1
    out = capsys.readouterr().out
    assert "rostest-test_ros_x.xml" in out and "did not run" in out
    assert "8 passed, 0 failed, 0 skipped" in out


def basics(tmp_path):
    results = layout(tmp_path, ["gtest-a.xml", "pytest-python.xml", "rostest-test_ros_x.xml"])
    suite(results / "gtest-a.xml", 3)
    suite(results / "pytest-python.xml", 5)
    return results


def test_a_test_node_counts_through_its_rosunit_file_once(tmp_path, capsys):
    # rostest's case "testx" for <test test-name="x">, whose node wrote rosunit-x.xml (2 cases)
    results = basics(tmp_path)
    suite(results / "rostest-test_ros_x.xml", 1, names=["testx"])
    suite(results / "rosunit-x.xml", 2, names=["test_a", "test_b"])
    assert summarize.main(str(results)) == 0
    assert "10 passed, 0 failed, 0 skipped" in capsys.readouterr().out


def test_a_node_failure_counts_even_when_rostest_says_ok(tmp_path, capsys):
    # seen under colcon test: rostest's case passed while the node's own case failed
    results = basics(tmp_path)
    suite(results / "rostest-test_ros_x.xml", 1, names=["testx"])
    suite(results / "rosunit-x.xml", 1, failures=1, names=["test_a"])
    assert summarize.main(str(results)) == 1
    assert "8 passed, 1 failed, 0 skipped" in capsys.readouterr().out


def test_a_test_node_that_never_started_fails(tmp_path, capsys):
    # a launch error: rostest's case fails and the node left no file of its own
    results = basics(tmp_path)
    suite(results / "rostest-test_ros_x.xml", 1, failures=1, names=["testx"])
    assert summarize.main(str(results)) == 1
    assert "8 passed, 1 failed, 0 skipped" in capsys.readouterr().out
