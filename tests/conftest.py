import numpy as np
import pytest

from replicate import WorldConfig, generate_forests, Stream


@pytest.fixture(scope="session")
def config():
    return WorldConfig()


@pytest.fixture(scope="session")
def forests(config):
    return generate_forests(config, 10, seed=0, stream=Stream.TRAIN)


@pytest.fixture
def rng():
    return np.random.default_rng(1234)
