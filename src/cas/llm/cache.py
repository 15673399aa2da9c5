"""Raw model responses in SQLite, keyed by (backend, model, prompt, parameters).

A rerun of the same command with the same model and settings reads the stored response, so it is
identical and costs nothing; `--no-cache` bypasses it.
"""

from __future__ import annotations

import hashlib
from datetime import datetime, timezone

from sqlalchemy import DateTime, String, Text, select
from sqlalchemy.dialects.sqlite import insert
from sqlalchemy.orm import Mapped, Session, mapped_column

from cas.db import Base, engine_for


class CachedResponse(Base):
    __tablename__ = "llm_responses"

    key: Mapped[str] = mapped_column(String(64), primary_key=True)
    backend: Mapped[str] = mapped_column(String(64))
    model: Mapped[str] = mapped_column(String(512))
    prompt: Mapped[str] = mapped_column(Text)
    params: Mapped[str] = mapped_column(Text)
    text: Mapped[str] = mapped_column(Text)
    created: Mapped[datetime] = mapped_column(DateTime(timezone=True))


def response_key(backend: str, model: str, prompt: str, params) -> str:
    payload = "\x1f".join((backend, model, prompt, params.cache_key()))
    return hashlib.sha256(payload.encode("utf-8")).hexdigest()


class ResponseCache:
    def __init__(self, db_path=None):
        self.engine = engine_for(db_path)

    def get(self, backend: str, model: str, prompt: str, params) -> str | None:
        key = response_key(backend, model, prompt, params)
        with Session(self.engine) as session:
            return session.scalar(select(CachedResponse.text).where(CachedResponse.key == key))

    def put(self, backend: str, model: str, prompt: str, params, text: str) -> None:
        row = dict(
            key=response_key(backend, model, prompt, params),
            backend=backend,
            model=model,
            prompt=prompt,
            params=params.cache_key(),
            text=text,
            created=datetime.now(timezone.utc),
        )
        with Session(self.engine) as session, session.begin():
            session.execute(insert(CachedResponse).values(**row).on_conflict_do_nothing())
