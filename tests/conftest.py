"""Shared fixtures: the repository root and an isolated derivation cache."""

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def cold_cache(tmp_path, monkeypatch):
    """A fresh, empty derivation cache for this test only."""
    d = tmp_path / "cache"
    monkeypatch.setenv("ROUGHDISKS_CACHE_DIR", str(d))
    return d
