"""Shared fixtures: the repository root and a cheap way to build and run diagrams."""

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="module")
def bip():
    """A bare Bip plant (no scene graph), its model handles and the controllers' Skeleton."""
    from pydrake.multibody.plant import MultibodyPlant

    from hydrowalk.control.skeleton import Skeleton
    from hydrowalk.model.character import load_character
    from hydrowalk.model.plant import add_character

    plant = MultibodyPlant(5e-4)
    model = add_character(plant, load_character())
    plant.Finalize()
    return plant, model, Skeleton(plant, model)
