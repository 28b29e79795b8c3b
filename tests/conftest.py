import pytest

import cafaxc


@pytest.fixture(scope="session")
def human():
    return cafaxc.preset("human-quadriceps")


@pytest.fixture(scope="session")
def mouse():
    return cafaxc.preset("mouse-edl")
