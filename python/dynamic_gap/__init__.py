"""dynamic_gap: the Dynamic Gap local planner.

Every stage of the C++ core is available here (compiled as ``dynamic_gap._core``); the
pure-Python modules add synthetic scenes, plotting and the command line.
"""

from dynamic_gap._core import *  # noqa: F401,F403 - the core's API is the package's API
from dynamic_gap._core import InvalidConfig, InvalidInput  # noqa: F401 - named for linters

__version__ = "0.1.0"
