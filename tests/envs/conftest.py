"""Shared helpers of the env tests."""

import warnings

import pytest

#: the checkers warn about unbounded Box entries; the observation is unbounded on purpose
INF_BOUND_WARNINGS = ("minimum value is -infinity", "maximum value is infinity")


@pytest.fixture(scope="session")
def checker_warnings():
    """checker_warnings(fn, *args) -> the warnings fn(*args) raised, but the unbounded-Box ones."""

    def run(fn, *args) -> list[str]:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            fn(*args)
        return [str(w.message) for w in caught if not any(s in str(w.message) for s in INF_BOUND_WARNINGS)]

    return run
