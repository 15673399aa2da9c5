"""The SQLite database (through SQLAlchemy): one engine per file, WAL mode so readers never block.

Every store (response cache, evaluation results, saved programs) declares its tables on `Base` and
calls `engine_for(path)`; tables are created on first use.
"""

from __future__ import annotations

import threading
from pathlib import Path

from sqlalchemy import create_engine, event
from sqlalchemy.engine import Engine
from sqlalchemy.orm import DeclarativeBase

from cas.paths import default_db_path


class Base(DeclarativeBase):
    pass


_engines: dict[str, Engine] = {}
_lock = threading.Lock()


def engine_for(path: str | Path | None = None) -> Engine:
    """The process-wide engine for a database file (created with its tables on first use)."""
    path = Path(path) if path else default_db_path()
    key = str(path.resolve()) if str(path) != ":memory:" else ":memory:"
    with _lock:
        engine = _engines.get(key)
        if engine is None:
            if key != ":memory:":
                path.parent.mkdir(parents=True, exist_ok=True)
            engine = create_engine(f"sqlite:///{key}", connect_args={"timeout": 30, "check_same_thread": False})
            event.listen(engine, "connect", _sqlite_pragmas)
            _import_models()
            Base.metadata.create_all(engine)
            _engines[key] = engine
        return engine


def _sqlite_pragmas(dbapi_conn, _record) -> None:
    cur = dbapi_conn.cursor()
    cur.execute("PRAGMA journal_mode=WAL")
    cur.execute("PRAGMA synchronous=NORMAL")
    cur.execute("PRAGMA foreign_keys=ON")
    cur.close()


def _import_models() -> None:
    """Import every module that declares tables, so create_all sees them all."""
    import cas.llm.cache  # noqa: F401

    for optional in ("cas.evaluate.store", "cas.web.store"):
        try:
            __import__(optional)
        except ImportError:
            pass
