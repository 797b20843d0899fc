"""Shared fixtures of the package's tests: run from the source tree's top (ctest's python_package
does), with PYTHONPATH at the build tree's python/ and AJAR_BUILD_DIR at the build tree."""

import os
import pathlib

import pytest

import ajar

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def ajar_program():
    """The `ajar` program of the same build."""
    build = pathlib.Path(os.environ.get("AJAR_BUILD_DIR", ROOT / "build"))
    program = build / "bench" / "ajar"
    if not program.exists():
        pytest.fail("no ajar program at %s (set AJAR_BUILD_DIR to the build tree)" % program)
    return str(program)


@pytest.fixture(scope="session")
def kitchen():
    return ajar.load_world(ROOT / "worlds" / "kitchen.yaml")


@pytest.fixture(scope="session")
def default_world():
    return ajar.load_world(ROOT / "worlds" / "default.yaml")
