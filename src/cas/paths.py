"""Where CAS keeps its state: `CAS_HOME` (default `~/.cache/cas`) holds the response cache and runs."""

from __future__ import annotations

import os
from pathlib import Path


def cas_home() -> Path:
    home = Path(os.environ.get("CAS_HOME") or Path.home() / ".cache" / "cas")
    home.mkdir(parents=True, exist_ok=True)
    return home


def default_db_path() -> Path:
    """The one SQLite database for cached responses, evaluation runs, programs and edit histories."""
    return Path(os.environ.get("CAS_DB") or cas_home() / "cas.db")
