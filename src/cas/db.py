"""The SQLite database (through SQLAlchemy): one engine per file, WAL mode so readers never block.

Every store (response cache, evaluation results, saved programs) declares its tables on `Base` and
calls `engine_for(path)`. Why tables are created here, lazily, from whatever is declared: this module
sits at the bottom of the package and must not import the stores above it; a store module is always
imported before its first `engine_for` call, so creating every table declared so far (again, when a
store declared after the engine was made asks) is enough.
"""

from __future__ import annotations

import threading
from pathlib import Path

from sqlalchemy import create_engine, event
from sqlalchemy.engine import Engine
from sqlalchemy.orm import DeclarativeBase

from cas import settings


class Base(DeclarativeBase):
    pass


_engines: dict[str, Engine] = {}
_tables_created: dict[str, int] = {}  # engine key -> number of declared tables at the last create_all
_lock = threading.Lock()


def engine_for(path: str | Path | None = None) -> Engine:
    """The process-wide engine for a database file (`CAS_DB` by default), with every declared table."""
    path = Path(path) if path else settings.db_path()
    key = str(path.resolve()) if str(path) != ":memory:" else ":memory:"
    with _lock:
        engine = _engines.get(key)
        if engine is None:
            if key != ":memory:":
                path.parent.mkdir(parents=True, exist_ok=True)
            engine = create_engine(f"sqlite:///{key}", connect_args={"timeout": 30, "check_same_thread": False})
            event.listen(engine, "connect", _sqlite_pragmas)
            _engines[key] = engine
        declared = len(Base.metadata.tables)
        if _tables_created.get(key) != declared:
            Base.metadata.create_all(engine)
            _tables_created[key] = declared
        return engine


def _sqlite_pragmas(dbapi_conn, _record) -> None:
    cur = dbapi_conn.cursor()
    cur.execute("PRAGMA journal_mode=WAL")
    cur.execute("PRAGMA synchronous=NORMAL")
    cur.execute("PRAGMA foreign_keys=ON")
    cur.close()
