import pytest

from elastogranular import params

# A small column (R = 2.5 cm, H_i = 6 cm) that runs in seconds with the standard preset.
SMALL = {"R_mold": 0.025, "H_i": 0.06}


@pytest.fixture
def small():
    return dict(SMALL)


@pytest.fixture
def paper_params():
    return params.validate({})
