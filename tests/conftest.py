"""Test-wide settings: every test session gets its own CAS_HOME (cache and databases), never ~/.cache/cas."""

import os
import tempfile

import pytest

_home = tempfile.mkdtemp(prefix="cas-test-home-")
os.environ["CAS_HOME"] = _home
os.environ.pop("CAS_DB", None)
os.environ.setdefault("CAS_THREADS", "2")


@pytest.fixture
def home_domain():
    from cas.domain.load import load_domain

    return load_domain("home")
