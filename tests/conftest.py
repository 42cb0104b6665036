"""Shared fixtures: the repository root and an isolated derivation cache."""

from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture
def repo() -> Path:
    return REPO


def pytest_collection_modifyitems(items):
    """The tests that need every generated file derived (the session's `rendered`) run on one
    xdist worker, so that the derivation from scratch is paid once, not once per worker."""
    for item in items:
        if {"rendered", "warm_cache"} & set(getattr(item, "fixturenames", ())):
            item.add_marker(pytest.mark.xdist_group("derivation"))


@pytest.fixture
def cold_cache(tmp_path, monkeypatch):
    """A fresh, empty derivation cache for this test only."""
    d = tmp_path / "cache"
    monkeypatch.setenv("ROUGHDISKS_CACHE_DIR", str(d))
    return d


@pytest.fixture(scope="session")
def session_cache(tmp_path_factory):
    """One derivation cache for the whole session, empty at its start."""
    from tests.helpers import environ

    d = tmp_path_factory.mktemp("derivation-cache")
    with environ("ROUGHDISKS_CACHE_DIR", str(d)):
        yield d


@pytest.fixture(scope="session")
def rendered(session_cache):
    """Every generated file, derived from scratch once per session."""
    from roughdisks import derivation

    return derivation.render_all()


@pytest.fixture
def warm_cache(tmp_path, rendered, session_cache, monkeypatch):
    """A copy, for this test only, of the session's derivation cache after every generated file
    was derived into it (a derive against it derives nothing; what the test plants stays here)."""
    import shutil

    d = tmp_path / "cache"
    shutil.copytree(session_cache, d)
    monkeypatch.setenv("ROUGHDISKS_CACHE_DIR", str(d))
    return d


@pytest.fixture(autouse=True)
def _no_kept_per_law_values():
    """Each test starts without the per-law values kept by earlier calls of the run-time
    path (a test that switches tables or solves off must see its own calls)."""
    from roughdisks import friction, rheology_table

    friction.forget(tables=False)
    rheology_table.forget()  # (a rheology table is per law: tests at that law would meet it)
