"""`cas data ...`: look at, count and export the datasets (thin wrappers over `cas.datasets`)."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Optional

import typer

from cas.cli_common import handle_errors, print_json
from cas.errors import BadInputError

data_app = typer.Typer(no_args_is_help=True, help="Datasets: VirtualHome, its critical-action form, the home reference set, Task Traces files.")


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""
    app.add_typer(data_app, name="data")


@data_app.command("list")
@handle_errors
def list_datasets() -> None:
    """The dataset names `load_dataset` and these commands accept."""
    from cas.datasets.registry import dataset_names

    for name in dataset_names():
        typer.echo(name)


@data_app.command("stats")
@handle_errors
def stats(
    name: str = typer.Argument(..., help="virtualhome[:withdoor|morepreconds], virtualhome-eup, virtualhome-home, home-reference, home-examples, tasktraces:PATH"),
    split: Optional[str] = typer.Option(None, "--split", help="train, validation, train-disjoint, validation-disjoint"),
    as_json: bool = typer.Option(False, "--json", help="One JSON object."),
) -> None:
    """Counts, lengths, vocabulary and top actions of a dataset."""
    from cas.datasets.stats import dataset_stats, format_stats

    figures = dataset_stats(name, split=split)
    if as_json:
        print_json(figures)
    else:
        typer.echo(format_stats(figures))


@data_app.command("show")
@handle_errors
def show(
    name: str = typer.Argument(..., help="Dataset name."),
    item_id: str = typer.Argument(..., help="Item id, e.g. withdoor/results_intentions_march-13-18/file1002_1"),
    as_json: bool = typer.Option(False, "--json", help="The export record as JSON."),
) -> None:
    """One item: its command(s) and reference sequence."""
    from cas.actions import format_sequence
    from cas.datasets.export import item_record
    from cas.datasets.registry import get_item

    item = get_item(name, item_id)
    if as_json:
        print_json(item_record(item))
        return
    typer.echo(f"id: {item.id}\ntitle: {item.title}\ndomain: {item.domain}")
    for i, command in enumerate(item.commands, start=1):
        typer.echo(f"command {i}: {command}")
    typer.echo("reference:")
    typer.echo(format_sequence(list(item.reference)) if item.reference else "(empty)")
    implied = item.meta.get("implied")
    if implied:
        typer.echo(f"not critical ({len(implied)}): " + ", ".join(f"{j['action']} [{j['rule']}]" for j in implied))


@data_app.command("export")
@handle_errors
def export(
    name: str = typer.Argument(..., help="Dataset name."),
    fmt: str = typer.Option("jsonl", "--format", help="jsonl (one record a line)."),
    split: Optional[str] = typer.Option(None, "--split", help="train, validation, train-disjoint, validation-disjoint"),
    limit: Optional[int] = typer.Option(None, "--limit", help="At most this many items."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Write here instead of stdout."),
) -> None:
    """Export a dataset: id, title, commands, reference actions as {"name", "args"}.

    `edits` exports the editor's saved corrections as (command, proposed, final) records, the training
    signal for later fine-tuning."""
    from cas.datasets.export import FORMATS, write_jsonl
    from cas.datasets.registry import load_dataset

    if fmt not in FORMATS:
        raise BadInputError(f"unknown format '{fmt}': use {', '.join(FORMATS)}")
    if name == "edits":
        _export_edits(out, limit)
        return
    items = load_dataset(name, split=split, limit=limit)
    if out is None:
        write_jsonl(items, sys.stdout)
        return
    try:
        with out.open("w", encoding="utf-8") as fh:
            n = write_jsonl(items, fh)
    except OSError as exc:
        raise BadInputError(f"cannot write {out}: {exc.strerror}") from None
    typer.echo(f"wrote {n} items to {out}", err=True)


def _export_edits(out: Optional[Path], limit: Optional[int]) -> None:
    import itertools
    import json

    from cas.web.store import export_edits

    def write(fh) -> int:
        n = 0
        for record in itertools.islice(export_edits(), limit):
            fh.write(json.dumps(record, ensure_ascii=False) + "\n")
            n += 1
        return n

    if out is None:
        write(sys.stdout)
        return
    try:
        with out.open("w", encoding="utf-8") as fh:
            n = write(fh)
    except OSError as exc:
        raise BadInputError(f"cannot write {out}: {exc.strerror}") from None
    typer.echo(f"wrote {n} programs to {out}", err=True)


@data_app.command("tasktraces-filter")
@handle_errors
def tasktraces_filter(
    path: Path = typer.Argument(..., help="A Task Traces export (JSON, the interface's record format)."),
    exclude: Optional[Path] = typer.Option(None, "--exclude", help="Hand-kept exclusion list: one sequence id a line, '# reason' allowed."),
    out: Optional[Path] = typer.Option(None, "--out", "-o", help="Write the kept sequences as JSON Lines here."),
    as_json: bool = typer.Option(False, "--json", help="Counts and drop reasons as one JSON object."),
    summarize: Optional[str] = typer.Option(None, "--summarize", help="Model spec: add the summarization step's command (temperature 0) to each kept sequence."),
) -> None:
    """Apply the paper's filters to Task Traces, with the count left after each stage."""
    from cas.datasets.export import write_jsonl
    from cas.datasets.task_traces import filter_file, summarize_items

    report = filter_file(path, exclude)
    if summarize:
        from cas.llm.registry import get_llm

        report.items = summarize_items(report.items, get_llm(summarize))
    if out is not None:
        try:
            with out.open("w", encoding="utf-8") as fh:
                write_jsonl(report.items, fh)
        except OSError as exc:
            raise BadInputError(f"cannot write {out}: {exc.strerror}") from None
    if as_json:
        print_json(report.to_dict())
        return
    for stage, count in report.stages:
        typer.echo(f"{count:5d}  {stage}")
    for seq_id, reason in report.dropped.items():
        typer.echo(f"dropped {seq_id}: {reason}")
