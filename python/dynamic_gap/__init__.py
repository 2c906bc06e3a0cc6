"""dynamic_gap: the Dynamic Gap local planner.

Every stage of the C++ core is available here (compiled as ``dynamic_gap._core``); the
pure-Python modules add synthetic scenes, plotting and the command line.
"""

from pkgutil import extend_path

# A catkin devel space splits the package: its compiled core in devel/, the sources here. A
# process started with this directory first on sys.path (a spawned Dask worker inherits the
# parent's sys.path) must still find the core: every `dynamic_gap` directory on sys.path is
# part of the package.
__path__ = extend_path(__path__, __name__)

from dynamic_gap._core import *  # noqa: E402,F401,F403 - the core's API is the package's API
from dynamic_gap._core import InvalidConfig, InvalidInput  # noqa: E402,F401 - named for linters


def _version() -> str:
    """The installed distribution's version (the wheel's dist-info, catkin's egg-info), both
    taken from package.xml at build time; package.xml itself in a source checkout or a catkin
    devel space (whose package path holds the source directory, python/dynamic_gap)."""
    from importlib import metadata

    try:
        return metadata.version("dynamic-gap")
    except metadata.PackageNotFoundError:
        import re
        from pathlib import Path

        roots = [Path(__file__).resolve().parents[2]] + [Path(p).resolve().parents[1] for p in __path__]
        for package_xml in (r / "package.xml" for r in roots):
            found = re.search(r"<version>([^<]+)</version>", package_xml.read_text()) if package_xml.is_file() else None
            if found:
                return found.group(1)
        return "unknown"


__version__ = _version()
