"""Shared pytest configuration."""

import os
from pathlib import Path

import pytest

# Numba's cache must be writable even when the checkout is not.
os.environ.setdefault(
    "NUMBA_CACHE_DIR", str(Path(__file__).resolve().parent.parent / ".cache" / "numba")
)

REPO = Path(__file__).resolve().parent.parent
THESIS = REPO.parent / "shared" / "000_07b24117d5620c88.txt"


@pytest.fixture(scope="session")
def repo_root() -> Path:
    return REPO
