"""Markers of the pytest suite, and the check that a run tests the build it was meant to.

``ros``: the test needs the ROS 1 layer (rospy, genpy and the message packages from Debian,
or an executable of the colcon build). The pip wheel has no ROS layer; its CI step
(scripts/test_wheel.sh) deselects these with ``-m "not ros"``, so they are neither run nor
counted there, and the colcon run runs them all.

``dask``: the test starts a Dask LocalCluster (``--backend dask``); it is skipped, saying so,
where Dask distributed cannot be imported. scripts/install_deps.sh installs it for the colcon
run; the wheel's venv and the sanitizer run deselect these (see those scripts for why).

``DYNAMIC_GAP_REQUIRE_INSTALLED_IN=DIR``: the session stops before any test unless
``dynamic_gap`` (and its compiled core) is imported from inside DIR, so a run meant for
the installed wheel can never test the source tree or the colcon install instead.
"""

import os
from pathlib import Path

import pytest


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "ros: needs the ROS 1 layer (rospy/genpy/messages or a colcon-built executable)")
    config.addinivalue_line(
        "markers", "dask: runs benchmark trials on a Dask LocalCluster (needs Dask distributed, python3-distributed)")
    required = os.environ.get("DYNAMIC_GAP_REQUIRE_INSTALLED_IN")
    if required:
        import dynamic_gap

        root = Path(required).resolve()
        for module in (dynamic_gap, dynamic_gap._core):
            where = Path(module.__file__).resolve()
            if not where.is_relative_to(root):
                raise pytest.UsageError(f"{module.__name__} is imported from {where}, not from inside {root} "
                                        "(DYNAMIC_GAP_REQUIRE_INSTALLED_IN)")
