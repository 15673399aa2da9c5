"""Test-wide settings, set by fixtures (nothing here changes the environment at import time).

Every test session gets its own CAS_HOME (cache and databases), never ~/.cache/cas; a test that wants
a home of its own asks for `cas_home`. CAS_THREADS defaults to 2 (the machines share their cores), and
the dequantized SmolLM2 that transformers needs (~40 s to make) is kept in one cache in the system
temp folder across sessions (`CAS_MODEL_CACHE`), unless the caller set either.
"""

import os
import tempfile
from pathlib import Path

import pytest


@pytest.fixture(scope="session", autouse=True)
def _session_settings(tmp_path_factory):
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("CAS_HOME", str(tmp_path_factory.mktemp("cas-home")))
        mp.delenv("CAS_DB", raising=False)
        mp.setenv("CAS_THREADS", os.environ.get("CAS_THREADS") or "2")
        mp.setenv("CAS_MODEL_CACHE", os.environ.get("CAS_MODEL_CACHE")
                  or str(Path(tempfile.gettempdir()) / "cas-test-model-cache"))
        yield


@pytest.fixture
def cas_home(tmp_path, monkeypatch) -> Path:
    """A CAS_HOME of this test's own (an empty cache and database)."""
    home = tmp_path / "cas-home"
    monkeypatch.setenv("CAS_HOME", str(home))
    monkeypatch.delenv("CAS_DB", raising=False)
    return home


@pytest.fixture
def home_domain():
    from cas.domain.load import load_domain

    return load_domain("home")
