"""Read Task Traces exports (Porfirio et al. 2023) and apply the paper's filters, counting each stage.

Format (data/task_traces/vocabulary.json, `record_format`): an object whose keys are `data/<workerId>`
(or a `data` object keyed by worker id), each with `command_history` mapping a task category to a list of
sequences; a sequence is a list of steps `{name, description, args: [{argname, argval}]}` where `name` is a
primitive (`move to`, `grab`, ...) and `argval` an entity name, `unspecified`, or free text for speech.
A sequence's id is `<workerId>/<TaskCategory>/<index>`.

Filter stages (paper section IV-C), each reported with the count left:
1. `read`: every sequence in the file.
2. `maps onto the home domain`: every step maps onto a `home` action by the post-processing keyword
   mapping (an `unspecified` argument or an unknown entity fails; `wait` is dropped as extraneous).
3. `critical actions described`: every critical action (cas.datasets.eup) has a step description.
4. `not excluded`: the sequence is not on the hand-kept exclusion list (the paper's purely social
   tasks and description/action mismatches were judged by people; the list records those judgements).
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path

from cas.actions import Action
from cas.datasets.base import DatasetItem
from cas.errors import DatasetError

UNSPECIFIED = "unspecified"
DOMAIN = "home"


@dataclass(frozen=True)
class TraceStep:
    name: str
    description: str
    args: tuple[tuple[str, str], ...]


@dataclass(frozen=True)
class Trace:
    id: str
    worker: str
    category: str
    steps: tuple[TraceStep, ...]
    summaries: tuple[str, ...] = ()  # optional extension: `{"steps": [...], "summaries": [...]}`


def read_task_traces(path: str | Path) -> list[Trace]:
    """Every sequence of an export file; a malformed record raises DatasetError naming where it is."""
    path = Path(path)
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise DatasetError(f"cannot read Task Traces file {path}: {exc.strerror}") from exc
    except ValueError as exc:
        raise DatasetError(f"{path}: not JSON: {exc}") from exc
    if not isinstance(data, dict):
        raise DatasetError(f"{path}: expected an object keyed by 'data/<workerId>'")
    workers = data["data"] if isinstance(data.get("data"), dict) else {
        k.split("/", 1)[1]: v for k, v in data.items() if k.startswith("data/")}
    if not workers:
        raise DatasetError(f"{path}: no 'data/<workerId>' records")
    traces = []
    for worker in sorted(workers):
        record = workers[worker]
        history = record.get("command_history") if isinstance(record, dict) else None
        if not isinstance(history, dict):
            raise DatasetError(f"{path}: data/{worker}: missing 'command_history'")
        for category in sorted(history):
            sequences = history[category]
            if not isinstance(sequences, list):
                raise DatasetError(f"{path}: data/{worker}/{category}: expected a list of sequences")
            for index, seq in enumerate(sequences):
                where = f"{path}: data/{worker}/command_history/{category}[{index}]"
                summaries: tuple[str, ...] = ()
                if isinstance(seq, dict):
                    summaries = tuple(str(s) for s in seq.get("summaries") or ())
                    seq = seq.get("steps")
                if not isinstance(seq, list):
                    raise DatasetError(f"{where}: a sequence is a list of steps")
                steps = tuple(_step(s, f"{where}[{i}]") for i, s in enumerate(seq))
                traces.append(Trace(f"{worker}/{category}/{index}", worker, category, steps, summaries))
    return traces


def _step(raw, where: str) -> TraceStep:
    if not isinstance(raw, dict) or not isinstance(raw.get("name"), str):
        raise DatasetError(f"{where}: a step is {{name, description, args}}")
    args = []
    for a in raw.get("args") or []:
        if not isinstance(a, dict) or "argval" not in a:
            raise DatasetError(f"{where}: an argument is {{argname, argval}}")
        args.append((str(a.get("argname", "")), str(a["argval"])))
    return TraceStep(raw["name"].strip(), str(raw.get("description") or "").strip(), tuple(args))


def read_exclusions(path: str | Path | None) -> dict[str, str]:
    """id -> reason, from `id  # reason` lines (blank lines and whole-line comments ignored)."""
    if path is None:
        return {}
    path = Path(path)
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise DatasetError(f"cannot read exclusion list {path}: {exc.strerror}") from exc
    out = {}
    for line in lines:
        body, _, reason = line.partition("#")
        if body.strip():
            out[body.strip()] = reason.strip() or "on the exclusion list"
    return out


def map_trace(trace: Trace, domain) -> tuple[list[tuple[int, Action]], str | None]:
    """(step index, home action) for each step that means something; or a reason the trace does not map."""
    from cas.pipeline.parse import RawAction
    from cas.pipeline.postprocess import postprocessor_for

    proc = postprocessor_for(domain)
    mapped = []
    for i, step in enumerate(trace.steps):
        values = [v for _, v in step.args if v.strip() and v.strip().lower() != UNSPECIFIED]
        if len(values) < len(step.args):
            return [], f"step {i + 1} ({step.name}) has an unspecified argument"
        action, problem = proc.map_action(RawAction(step.name, tuple(values), step.name))
        if action is None:
            return [], f"step {i + 1} ({step.name}): {problem}"
        if domain.actions[action.name].extraneous:
            continue
        mapped.append((i, action))
    if not mapped:
        return [], "no step maps onto an action"
    return mapped, None


@dataclass
class FilterReport:
    stages: list[tuple[str, int]] = field(default_factory=list)
    dropped: dict[str, str] = field(default_factory=dict)
    items: list[DatasetItem] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"stages": [{"stage": s, "count": n} for s, n in self.stages], "dropped": self.dropped,
                "kept": [i.id for i in self.items]}


def filter_traces(traces: list[Trace], exclusions: dict[str, str] | None = None) -> FilterReport:
    """The paper's filters with counts; kept sequences become home-domain items of critical actions."""
    from cas.datasets import eup
    from cas.datasets.summarize import task_descriptions
    from cas.domain.load import load_domain

    domain = load_domain(DOMAIN)
    exclusions = exclusions or {}
    report = FilterReport()
    report.stages.append(("read", len(traces)))
    mapped_ok = []
    for trace in traces:
        mapped, problem = map_trace(trace, domain)
        if problem:
            report.dropped[trace.id] = f"does not map: {problem}"
        else:
            mapped_ok.append((trace, mapped))
    report.stages.append(("maps onto the home domain", len(mapped_ok)))
    described = []
    for trace, mapped in mapped_ok:
        judgements = eup.judge([a for _, a in mapped], domain)
        critical = [(i, a) for (i, a), j in zip(mapped, judgements) if j.critical]
        missing = [i for i, _ in critical if not trace.steps[i].description]
        if missing:
            report.dropped[trace.id] = "critical action(s) without a description: step " + ", ".join(str(i + 1) for i in missing)
        else:
            described.append((trace, critical))
    report.stages.append(("critical actions described", len(described)))
    for trace, critical in described:
        if trace.id in exclusions:
            report.dropped[trace.id] = f"excluded: {exclusions[trace.id]}"
            continue
        report.items.append(DatasetItem(
            id=trace.id,
            title=trace.category,
            commands=trace.summaries,
            reference=tuple(a for _, a in critical),
            domain=DOMAIN,
            meta={
                "category": trace.category,
                "worker": trace.worker,
                "task": task_descriptions().get(trace.category, ""),
                "descriptions": [trace.steps[i].description for i, _ in critical],
                "step_descriptions": [s.description for s in trace.steps if s.description],
                "source": "Task Traces export",
            },
        ))
    report.stages.append(("not excluded", len(report.items)))
    return report


def filter_file(path: str | Path, exclude: str | Path | None = None) -> FilterReport:
    return filter_traces(read_task_traces(path), read_exclusions(exclude))


def load_task_traces_dataset(spec: str) -> tuple[list[DatasetItem], dict]:
    """`PATH` or `PATH?exclude=FILE` -> (kept items, notes with the stage counts)."""
    path, _, query = spec.partition("?")
    exclude = None
    if query:
        key, _, value = query.partition("=")
        if key != "exclude" or not value:
            raise DatasetError(f"tasktraces:{spec}: only '?exclude=FILE' is understood")
        exclude = value
    report = filter_file(path, exclude)
    return report.items, {"filter_stages": dict(report.stages), "dropped": len(report.dropped)}


def summarize_items(items: list[DatasetItem], llm) -> list[DatasetItem]:
    """Add the summarization step's command to each kept sequence (the paper's third summary).

    The prompt is the category's task description and the sequence's step descriptions, in order; the
    generated command is appended to `commands` and its provenance recorded in `meta["generated"]`.
    """
    from dataclasses import replace

    from cas.datasets.summarize import summarize, task_for

    out = []
    for item in items:
        text, provenance = summarize(task_for(item.meta["category"]), item.meta["step_descriptions"], llm)
        meta = dict(item.meta)
        meta["generated"] = {k: v for k, v in provenance.items() if k != "raw"}
        commands = item.commands + ((text,) if text else ())
        out.append(replace(item, commands=commands, meta=meta))
    return out
