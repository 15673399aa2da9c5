"""Evaluation runs in SQLite: one row per run, one row per (item, model, command) result.

Why a row per result, committed as soon as it is computed: a run killed at any moment (SIGINT, SIGKILL)
keeps everything finished so far, and the unique key (run, item, model, command) makes a restart skip
exactly those rows, so nothing is lost or counted twice.
"""

from __future__ import annotations

import json
from datetime import datetime, timezone

from sqlalchemy import DateTime, Float, ForeignKey, Integer, String, Text, UniqueConstraint, delete, select
from sqlalchemy.dialects.sqlite import insert
from sqlalchemy.orm import Mapped, Session, mapped_column

from cas.db import Base, engine_for
from cas.errors import BadInputError
from cas.evaluate.measures import NAMES


class EvalRun(Base):
    __tablename__ = "eval_runs"

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    name: Mapped[str] = mapped_column(String(200), unique=True)
    dataset: Mapped[str] = mapped_column(String(500))
    split: Mapped[str | None] = mapped_column(String(64), nullable=True)
    limit: Mapped[int | None] = mapped_column(Integer, nullable=True)
    mode: Mapped[str] = mapped_column(String(32))
    models: Mapped[str] = mapped_column(Text)  # JSON list of specs
    info: Mapped[str] = mapped_column(Text)  # JSON: command line, code version, model descriptions
    created: Mapped[datetime] = mapped_column(DateTime(timezone=True))


class EvalResult(Base):
    __tablename__ = "eval_results"
    __table_args__ = (UniqueConstraint("run_id", "item_id", "model", "command_index", name="uq_eval_result"),)

    id: Mapped[int] = mapped_column(Integer, primary_key=True, autoincrement=True)
    run_id: Mapped[int] = mapped_column(ForeignKey("eval_runs.id", ondelete="CASCADE"), index=True)
    item_id: Mapped[str] = mapped_column(String(500))
    title: Mapped[str] = mapped_column(String(500), default="")
    model: Mapped[str] = mapped_column(String(500))
    command_index: Mapped[int] = mapped_column(Integer)
    command: Mapped[str] = mapped_column(Text)
    domain: Mapped[str] = mapped_column(String(200))
    reference: Mapped[str] = mapped_column(Text)  # canonical text, one action a line
    actions: Mapped[str] = mapped_column(Text)  # the final sequence
    raw: Mapped[str] = mapped_column(Text)  # JSON: raw model responses
    details: Mapped[str] = mapped_column(Text)  # JSON: removed, filled_in, skipped, state changes, timings
    plan_difference: Mapped[float | None] = mapped_column(Float, nullable=True)
    plan_difference_multiset: Mapped[float | None] = mapped_column(Float, nullable=True)
    levenshtein: Mapped[float | None] = mapped_column(Float, nullable=True)
    length_discrepancy: Mapped[float | None] = mapped_column(Float, nullable=True)
    final_state_similarity: Mapped[float | None] = mapped_column(Float, nullable=True)
    final_state_similarity_symmetric: Mapped[float | None] = mapped_column(Float, nullable=True)
    error: Mapped[str | None] = mapped_column(Text, nullable=True)
    error_kind: Mapped[str | None] = mapped_column(String(32), nullable=True)  # "backend" rows are retried
    seconds: Mapped[float] = mapped_column(Float, default=0.0)
    created: Mapped[datetime] = mapped_column(DateTime(timezone=True))


class RunStore:
    """The runs and results of one database file."""

    def __init__(self, db_path=None):
        self.engine = engine_for(db_path)

    def get_run(self, name: str) -> EvalRun | None:
        with Session(self.engine) as s:
            return s.scalar(select(EvalRun).where(EvalRun.name == name))

    def require_run(self, name: str) -> EvalRun:
        run = self.get_run(name)
        if run is None:
            names = self.run_names()
            hint = f"; runs: {', '.join(names[-10:])}" if names else "; there are no runs yet"
            raise BadInputError(f"no evaluation run '{name}'{hint}")
        return run

    def run_names(self) -> list[str]:
        with Session(self.engine) as s:
            return list(s.scalars(select(EvalRun.name).order_by(EvalRun.id)))

    def create_run(self, name: str, dataset: str, split, limit, mode: str, models: list[str], info: dict) -> EvalRun:
        with Session(self.engine) as s, s.begin():
            s.execute(insert(EvalRun).values(
                name=name, dataset=dataset, split=split, limit=limit, mode=mode, models=json.dumps(models),
                info=json.dumps(info, default=str), created=datetime.now(timezone.utc)).on_conflict_do_nothing())
        return self.require_run(name)

    def update_info(self, run_id: int, info: dict) -> None:
        with Session(self.engine) as s, s.begin():
            run = s.get_one(EvalRun, run_id)
            run.info = json.dumps(info, default=str)

    def done_keys(self, run_id: int) -> set[tuple[str, str, int]]:
        """Results already stored (backend failures excluded: those are retried)."""
        with Session(self.engine) as s:
            rows = s.execute(select(EvalResult.item_id, EvalResult.model, EvalResult.command_index,
                                    EvalResult.error_kind).where(EvalResult.run_id == run_id))
            return {(r[0], r[1], r[2]) for r in rows if r[3] != "backend"}

    def drop_retryable(self, run_id: int) -> int:
        with Session(self.engine) as s, s.begin():
            res = s.execute(delete(EvalResult).where(EvalResult.run_id == run_id, EvalResult.error_kind == "backend"))
            return getattr(res, "rowcount", 0) or 0  # a CursorResult for a DELETE

    def add_result(self, run_id: int, row: dict) -> bool:
        """Store one result; False when that (item, model, command) is already there."""
        values = {**row, "run_id": run_id, "created": datetime.now(timezone.utc)}
        for key in ("raw", "details"):
            if not isinstance(values.get(key), str):
                values[key] = json.dumps(values.get(key) or {}, ensure_ascii=False, default=str)
        with Session(self.engine) as s, s.begin():
            res = s.execute(insert(EvalResult).values(**values).on_conflict_do_nothing())
            return bool(getattr(res, "rowcount", 0))  # a CursorResult for an INSERT

    def results(self, run_id: int) -> list[dict]:
        with Session(self.engine) as s:
            rows = s.scalars(select(EvalResult).where(EvalResult.run_id == run_id).order_by(EvalResult.id))
            return [_row_dict(r) for r in rows]


def _row_dict(r: EvalResult) -> dict:
    out = {c: getattr(r, c) for c in ("item_id", "title", "model", "command_index", "command", "domain",
                                      "reference", "actions", "error", "error_kind", "seconds")}
    out.update({m: getattr(r, m) for m in NAMES})
    out["raw"] = json.loads(r.raw or "{}")
    out["details"] = json.loads(r.details or "{}")
    return out
