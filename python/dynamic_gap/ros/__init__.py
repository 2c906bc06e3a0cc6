"""ROS 1 glue of the Python side: the built-in simulator as a node (``sim_node``) and the
checks of the launch files' planner YAML.

Only :mod:`dynamic_gap.ros.sim_node` and :mod:`~dynamic_gap.ros.move_base_goal` import
rospy. The other modules are ROS-free (:mod:`~dynamic_gap.ros.sim_loop`,
:mod:`~dynamic_gap.ros.planner_params`, :mod:`~dynamic_gap.ros.launch_files`) or need only
the message classes (:mod:`~dynamic_gap.ros.messages`), so they are tested without a ROS
master and ``import dynamic_gap`` (and ``dynamic_gap.ros``) never needs ROS. ROS 1 is not on
PyPI: a module that needs it, imported where it is absent (the pip wheel), raises
:class:`RosUnavailable` saying so instead of a bare "No module named 'rospy'".
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator


class RosUnavailable(ImportError):
    """A module of dynamic_gap.ros needs ROS 1's Python packages and they are not installed."""


@contextlib.contextmanager
def ros_imports(module: str) -> Iterator[None]:
    """Wraps a module's ROS imports: a missing one becomes :class:`RosUnavailable` naming
    the module, the missing package and where ROS 1 comes from. Other import errors pass."""
    try:
        yield
    except ModuleNotFoundError as e:
        if e.name is None:
            raise
        missing = e.name.split(".")[0]
        raise RosUnavailable(
            f"{module} needs ROS 1's Python packages: rospy, genpy and the message packages "
            f"(missing: {missing}). They are not on PyPI: "
            "install ROS 1 (on Debian: scripts/install_deps.sh) and use the colcon build "
            "(README, Quick start). The pip package has the core, the simulator and the "
            "benchmarks without ROS.",
            name=missing,
        ) from e
