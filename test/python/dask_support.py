"""The ``dask`` mark of the tests that start a Dask LocalCluster (see conftest.py): skipped,
saying why, only where Dask distributed cannot be imported."""

import importlib.util

import pytest

HAVE_DASK = importlib.util.find_spec("distributed") is not None
#: marks for a test or a pytest.param
DASK_MARKS = [pytest.mark.dask,
              pytest.mark.skipif(not HAVE_DASK, reason="Dask distributed cannot be imported (Debian: "
                                                       "python3-distributed, installed by scripts/install_deps.sh)")]


def needs_dask(test):
    """Decorator: the `dask` marks."""
    for mark in DASK_MARKS:
        test = mark(test)
    return test
