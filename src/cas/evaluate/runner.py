"""Batch evaluation: every command of every item through every model, scored and stored as it finishes.

A run is named; its rows live in SQLite (cas.evaluate.store). Starting a run that exists resumes it: the
(item, model, command) triples already stored are skipped, so a run killed by SIGINT or SIGKILL finishes
on restart with nothing lost or duplicated. A failure on one item (a malformed model answer, an unknown
action, an empty reference, a planner that gives up, an unreachable server) becomes that row's recorded
error; the run goes on. Rows that failed in the backend are retried on resume. Starting it with a larger
limit or another model extends it (only the missing rows are computed); a setting that would change the
rows already stored is refused (cas.evaluate.store.open_run decides, atomically).

Concurrency: up to `concurrency` jobs in threads. Local engines (llama.cpp, transformers) run one call at
a time behind a per-model lock; HTTP backends (openai, anthropic) use the threads, which is how a vLLM
cluster serves thousands of items.
"""

from __future__ import annotations

import dataclasses
import logging
import subprocess
import threading
import time
from concurrent.futures import FIRST_COMPLETED, ThreadPoolExecutor, wait
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path
from typing import Callable

from cas.actions import format_sequence
from cas.errors import BackendError, BadInputError, CasError, DatasetError
from cas.evaluate.anchors import is_anchor, make_anchor
from cas.evaluate.measures import NAMES
from cas.evaluate.store import RunSettings, RunStore, conflict, refusal, settings_of
from cas.pipeline.translate import Mode, as_mode
from cas.version import __version__

HTTP_BACKENDS = ("openai", "anthropic")
log = logging.getLogger(__name__)


@dataclass
class EvalConfig:
    dataset: str
    models: list[str]
    split: str | None = None
    limit: int | None = None
    run: str | None = None
    concurrency: int = 1
    mode: Mode = "pretrained"
    shots: int | None = None  # worked examples in the pretrained prompt; None: the pipeline's default
    db_path: str | None = None
    command_line: str | None = None


@dataclass
class RunSummary:
    run: str
    total: int
    done_before: int
    added: int
    errors: int
    seconds: float
    how: str = "created"  # created, resumed or extended (cas.evaluate.store.open_run)
    per_model: dict = field(default_factory=dict)

    def to_dict(self) -> dict:
        return self.__dict__.copy()


def code_version() -> str:
    """`git describe` of the source tree, else the package version."""
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "describe", "--always", "--dirty", "--tags"], cwd=here, capture_output=True,
                             text=True, timeout=5)
        if out.returncode == 0 and out.stdout.strip():
            return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return f"cas {__version__}"


def load_items(dataset: str, split: str | None = None, limit: int | None = None) -> list:
    """Items of a registered dataset or of a `cas-items/1` JSONL file (`--split` picks its records by
    their `split` field)."""
    from cas.datasets.registry import load_dataset

    return load_dataset(dataset, split=split, limit=limit)


def default_run_name(cfg: EvalConfig) -> str:
    """The dataset (a file's stem), its split, and the mode and shots where not the defaults.

    Why the limit and the models are left out: a run grows (a larger --limit, another model extends it),
    so the same dataset and settings name the same run, and the name stays short.
    """
    path = Path(cfg.dataset)
    dataset = path.stem if cfg.dataset.endswith(".jsonl") else cfg.dataset
    parts = [dataset, cfg.split or "", cfg.mode if cfg.mode != "pretrained" else "",
             f"shots{cfg.shots}" if cfg.shots is not None else ""]
    name = "-".join(p for p in parts if p)
    return "".join(c if c.isalnum() or c in "-_.@" else "_" for c in name)[:120]


def pipeline_config(cfg: EvalConfig):
    """The pipeline settings a run's options give (recorded in the run's info); each model spec's
    `+options` are applied over them when its pipeline is built (`pipeline_from_spec`)."""
    from cas.pipeline.pipeline import PipelineConfig

    base = PipelineConfig(mode=as_mode(cfg.mode))
    if cfg.shots is not None:
        base = dataclasses.replace(base, shots=cfg.shots)
    return base


class _Model:
    """One model spec, ready to answer (a pipeline per domain, or an anchor)."""

    def __init__(self, spec: str, cfg: EvalConfig, items: list, llm=None):
        self.spec = spec
        self.cfg = cfg
        self.resolved = resolved_spec(spec, items)  # `default`: the dataset's domain's default model
        self.anchor = make_anchor(spec, cfg.dataset, cfg.split, items) if is_anchor(spec) else None
        self.llm = None
        self.lock: threading.Lock | None = None
        self._pipelines: dict[str, object] = {}
        if self.anchor is None:
            from cas.llm.registry import get_llm

            self.llm = llm if llm is not None else get_llm(self.resolved, db_path=cfg.db_path)
            if not getattr(self.llm, "concurrent", self.llm.backend in HTTP_BACKENDS):
                self.lock = threading.Lock()

    def describe(self) -> dict:
        if self.anchor is not None:
            return {"spec": self.spec, "backend": "anchor"}
        assert self.llm is not None
        try:
            out = self.llm.describe()
        except CasError as exc:
            return {"spec": self.spec, "error": str(exc)}
        return {**out, "spec": self.spec, "resolved": out.get("spec")} if out.get("spec") != self.spec else out

    def pipeline(self, domain):
        p = self._pipelines.get(domain.name)
        if p is None:
            from cas.datasets.pools import pipeline_from_spec

            p = self._pipelines[domain.name] = pipeline_from_spec(domain, self.resolved, pipeline_config(self.cfg),
                                                                  llm=self.llm)
        return p

    def answer(self, item, command: str, domain) -> tuple[list, dict, dict]:
        """(actions, raw responses, details) for one command."""
        if self.anchor is not None:
            res = self.anchor.predict(item, command)
            if res.error:
                raise _ItemError(res.error, "anchor")
            return res.actions, res.raw, {}
        if self.lock is not None:
            with self.lock:
                result = self.pipeline(domain).translate(command)
        else:
            result = self.pipeline(domain).translate(command)
        details = {"removed": [r.to_dict() for r in result.removed], "entities": result.entities,
                   "timings": result.timings, "cached": result.cached, "chosen": result.chosen,
                   "candidates": result.candidates}
        # the steps each repair put in, so a stored answer tells which of its steps no model wrote
        added = {name: [str(a) for a in getattr(result, name)] for name in ADDED if getattr(result, name)}
        if added:
            details["added"] = added
        return result.actions, result.raw, details


# PipelineResult's lists of steps a repair put in or changed (cas.pipeline.pipeline), stored per answer
ADDED = ("completed", "clauses_added", "coordinated", "turned", "swapped", "given", "arrived", "fetched", "reordered")


class _ItemError(Exception):
    def __init__(self, message: str, kind: str):
        super().__init__(message)
        self.kind = kind


def evaluate_one(model: _Model, item, index: int, command: str) -> dict:
    """One stored row: the model's answer, scored against the reference, or the recorded reason why not."""
    from cas.domain.load import load_domain
    from cas.evaluate.metrics import score_pair

    start = time.perf_counter()
    row = {"item_id": item.id, "title": item.title, "model": model.spec, "command_index": index,
           "command": command, "domain": item.domain, "reference": format_sequence(list(item.reference)),
           "actions": "", "raw": {}, "details": {}, "error": None, "error_kind": None}
    try:
        domain = load_domain(item.domain)
        actions, raw, details = model.answer(item, command, domain)
        row.update(actions=format_sequence(actions), raw=raw, details=details)
        if not item.reference:
            raise _ItemError("empty reference: no measure is defined", "data")
        scores = score_pair(domain, item.reference, actions, item.initial_state)
        row.update({m: scores[m] for m in NAMES})
        details.update({k: scores[k] for k in ("filled_in", "skipped", "reference_changes", "candidate_changes",
                                               "final_state_error") if k in scores})
    except _ItemError as exc:
        row.update(error=str(exc), error_kind=exc.kind)
    except BackendError as exc:
        row.update(error=str(exc), error_kind="backend")
    except CasError as exc:
        row.update(error=str(exc), error_kind="input")
    except Exception as exc:  # noqa: BLE001 - one bad item must be a recorded row, never a crashed run
        log.debug("internal error on item %s, model %s", item.id, model.spec, exc_info=True)
        row.update(error=f"{type(exc).__name__}: {exc}", error_kind="internal")
    row["seconds"] = time.perf_counter() - start
    return row


def resolved_spec(spec: str, items: list) -> str:
    """The spec the model runs as: `default` is the evaluated domain's own default model, with the
    spec's options on top (cas.pipeline.pipeline.resolve_default); any other spec is itself."""
    if not items or is_anchor(spec) or spec.partition("+")[0] != "default":
        return spec
    from cas.domain.load import load_domain
    from cas.pipeline.pipeline import resolve_default

    return resolve_default(spec, load_domain(items[0].domain))


def pool_answers(spec: str, items: list) -> int:
    """How many evaluated items a model's example pool holds as they are (the same first command and
    program). Such a pool hands the pipeline the reference itself: the nearest neighbour is the answer,
    and the scores measure copying, not translation. The usual cause is evaluating a split the pool
    contains (`+examples=virtualhome-eup@train` on `--split dev`, which is part of train)."""
    if is_anchor(spec) or not items:
        return 0
    from cas.datasets.pools import example_pool
    from cas.llm.registry import spec_options

    pool_spec = spec_options(resolved_spec(spec, items))[1].get("examples")
    if not pool_spec:
        return 0
    pool = {(ex.command, tuple(ex.actions)) for ex in example_pool(pool_spec)}
    return sum(1 for item in items if item.commands and (item.commands[0], tuple(item.reference)) in pool)


def refuse_pool_with_answers(spec: str, items: list, cfg: EvalConfig) -> None:
    """Refuse a run whose model retrieves from a pool that contains most of the evaluated items (the split
    is inside the pool); a few items in both are duplicates the data itself holds (VirtualHome has the
    same description and program in its train and validation splits a few times) and are only logged."""
    found = pool_answers(spec, items)
    if 0 < found <= len(items) // 2:
        log.warning("%d of the %d items are also in the example pool of '%s' (duplicates in the data)", found, len(items), spec)
    elif found:
        where = f"split '{cfg.split}' of " if cfg.split else ""
        raise BadInputError(f"model '{spec}' retrieves from an example pool that holds {found} of the {len(items)} items of "
                            f"{where}'{cfg.dataset}' with their reference programs: its scores would measure copying "
                            "the answer. Give it a pool without them (e.g. +examples=DATASET@train-fit to evaluate on dev)")


def run_evaluation(cfg: EvalConfig, progress: bool = True, on_row: Callable[[dict], None] | None = None,
                   llms: dict | None = None) -> RunSummary:
    """Run (or resume) an evaluation; every finished row is committed before the next is counted.

    `llms` maps a model spec to an LLM object already built (a library caller's own backend, or a
    ScriptedLLM in tests); other specs go through `cas.llm.registry.get_llm`. An LLM with a true
    `concurrent` attribute (HTTP backends by default) is called from several threads at once.
    """
    if not cfg.models:
        raise BadInputError("give at least one --model")
    if cfg.concurrency < 1:
        raise BadInputError("--concurrency must be 1 or more")
    if cfg.limit is not None and cfg.limit < 1:
        raise BadInputError("--limit must be 1 or more (leave it out for every item)")
    items = load_items(cfg.dataset, cfg.split, cfg.limit)
    if not any(item.commands for item in items):  # an empty run would be stored and reported as if it measured something
        where = f"split '{cfg.split}' of " if cfg.split else ""
        raise DatasetError(f"{where}dataset '{cfg.dataset}' has no items with a command: nothing to evaluate")
    store = RunStore(cfg.db_path)
    name = cfg.run or default_run_name(cfg)
    wanted = RunSettings(cfg.dataset, cfg.split, cfg.limit, cfg.mode, cfg.shots, tuple(cfg.models))
    existing = store.get_run(name)
    if existing is not None:  # a quick refusal before any model loads; open_run decides, atomically
        problem = conflict(settings_of(existing), wanted)
        if problem:
            raise refusal(name, problem)
    for spec in cfg.models:
        refuse_pool_with_answers(spec, items, cfg)
    models = [_Model(spec, cfg, items, (llms or {}).get(spec)) for spec in cfg.models]
    info = {"command": cfg.command_line, "code_version": code_version(), "models": [m.describe() for m in models],
            "dataset": cfg.dataset, "split": cfg.split, "limit": cfg.limit, "items": len(items), "mode": cfg.mode,
            "shots": cfg.shots, "pipeline": dataclasses.asdict(pipeline_config(cfg)),
            "started": datetime.now(timezone.utc).isoformat()}
    run = store.open_run(name, wanted, info)
    store.drop_retryable(run.id)
    done = store.done_keys(run.id)
    jobs = [(m, item, i, cmd) for item in items for m in models for i, cmd in enumerate(item.commands)]
    total = len(jobs)
    todo = [j for j in jobs if (j[1].id, j[0].spec, j[2]) not in done]
    start = time.perf_counter()
    added = errors = 0
    bar = _progress(progress, total, total - len(todo))
    try:
        with ThreadPoolExecutor(max_workers=cfg.concurrency) as pool:
            pending = set()
            queue = iter(todo)
            for job in queue:
                pending.add(pool.submit(evaluate_one, *job))
                if len(pending) >= cfg.concurrency * 2:
                    break
            while pending:
                finished, pending = wait(pending, return_when=FIRST_COMPLETED)
                for fut in finished:
                    row = fut.result()
                    if store.add_result(run.id, row):
                        added += 1
                        errors += row["error"] is not None
                    if on_row:
                        on_row(row)
                    bar.advance()
                    nxt = next(queue, None)
                    if nxt is not None:
                        pending.add(pool.submit(evaluate_one, *nxt))
    finally:
        bar.close()
    summary = RunSummary(run=name, total=total, done_before=total - len(todo), added=added, errors=errors,
                         seconds=round(time.perf_counter() - start, 2), how=run.how)
    from cas.evaluate.stats import model_means

    summary.per_model = model_means(store.results(run.id))
    return summary


class _progress:
    """A rich progress bar with rate and ETA (a no-op when disabled)."""

    def __init__(self, enabled: bool, total: int, completed: int):
        self.p = None
        if not enabled:
            return
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

        self.p = Progress(TextColumn("evaluate"), BarColumn(), MofNCompleteColumn(),
                          TextColumn("{task.fields[rate]}"), TimeElapsedColumn(), TextColumn("ETA"),
                          TimeRemainingColumn(), transient=False, console=Console(stderr=True))  # stdout: --json
        self.p.start()
        self.task = self.p.add_task("evaluate", total=total, completed=completed, rate="")
        self.t0 = time.perf_counter()
        self.n = 0

    def advance(self) -> None:
        if self.p is None:
            return
        self.n += 1
        rate = self.n / max(time.perf_counter() - self.t0, 1e-9)
        self.p.update(self.task, advance=1, rate=f"{rate:.2f}/s")

    def close(self) -> None:
        if self.p is not None:
            self.p.stop()
