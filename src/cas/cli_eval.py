"""`cas score`, `cas evaluate`, `cas report`: thin wrappers over cas.evaluate."""

from __future__ import annotations

import shlex
import sys
from typing import List, Optional

import typer

from cas.cli_common import handle_errors, print_json


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""

    @app.command("score")
    @handle_errors
    def score(
        reference: str = typer.Option(..., "--reference", "-r", help='the human program, e.g. "move_to(kitchen) grab(soda)"'),
        candidate: str = typer.Option(..., "--candidate", "-c", help="the program to score"),
        domain: str = typer.Option("home", "--domain", "-d", help="built-in domain name or YAML path"),
        json_out: bool = typer.Option(False, "--json", help="print JSON"),
    ) -> None:
        """Every human-likeness measure for one (reference, candidate) pair."""
        from cas.actions import parse_sequence
        from cas.domain.load import load_domain
        from cas.evaluate.metrics import score_pair

        dom = load_domain(domain)
        result = score_pair(dom, parse_sequence(reference), parse_sequence(candidate))
        if json_out:
            print_json(result)
            return
        for key in ("plan_difference", "plan_difference_multiset", "levenshtein", "length_discrepancy",
                    "final_state_similarity", "final_state_similarity_symmetric"):
            value = result[key]
            text = f"{value:.3f}" if isinstance(value, float) else "undefined (the reference changes nothing)" \
                if value is None and "final_state_error" not in result else str(value)
            typer.echo(f"{key:34s} {text}")
        if "final_state_error" in result:
            typer.echo(f"final state: {result['final_state_error']}")
        for f in result["filled_in"]:
            typer.echo(f"filled in ({f['program']}): {' '.join(f['actions'])} before {f['before']}  [{f['reason']}]")
        for s in result["skipped"]:
            typer.echo(f"skipped ({s['program']}): {s['action']}  [{s['reason']}]")

    @app.command("evaluate")
    @handle_errors
    def evaluate(
        dataset: str = typer.Option(..., "--dataset", help="dataset name (cas data list) or a JSONL file of items"),
        model: List[str] = typer.Option(..., "--model", "-m", help="model spec or anchor:human|retrieval|empty; repeatable"),
        split: Optional[str] = typer.Option(None, "--split", help="train or validation"),
        limit: Optional[int] = typer.Option(None, "--limit", help="first N items"),
        run: Optional[str] = typer.Option(None, "--run", help="run name (default: from the settings); an existing run resumes"),
        concurrency: int = typer.Option(1, "--concurrency", help="parallel jobs (HTTP backends; local models run one at a time)"),
        mode: str = typer.Option("pretrained", "--mode", help="pretrained or finetuned prompt"),
        shots: Optional[int] = typer.Option(None, "--shots", help="worked examples in the pretrained prompt (default: the pipeline's)"),
        db: Optional[str] = typer.Option(None, "--db", help="SQLite file (default $CAS_HOME/cas.db)"),
        json_out: bool = typer.Option(False, "--json", help="print a JSON summary at the end"),
        no_progress: bool = typer.Option(False, "--no-progress", help="no progress bar"),
    ) -> None:
        """Run models over a dataset, score every answer and store it (resumable)."""
        from cas.evaluate.runner import EvalConfig, run_evaluation

        cfg = EvalConfig(dataset=dataset, models=list(model), split=split, limit=limit, run=run,
                         concurrency=concurrency, mode=mode, shots=shots, db_path=db,
                         command_line="cas " + " ".join(shlex.quote(a) for a in sys.argv[1:]))
        summary = run_evaluation(cfg, progress=not no_progress)
        if json_out:
            print_json(summary.to_dict())
            return
        typer.echo(f"run {summary.run}: {summary.added} new rows ({summary.done_before} already done, "
                   f"{summary.errors} with errors) of {summary.total}, {summary.seconds:.1f} s")
        for name, m in summary.per_model.items():
            typer.echo(f"  {name:28s} items {m['items']:4d}  plan_diff {_f(m['plan_difference'])}  "
                       f"lev {_f(m['levenshtein'])}  fss {_f(m['final_state_similarity'])}  "
                       f"len {_f(m['length_discrepancy'])}")
        typer.echo(f"report: cas report {shlex.quote(summary.run)} --out DIR" + (f" --db {shlex.quote(db)}" if db else ""))

    @app.command("report")
    @handle_errors
    def report(
        run: str = typer.Argument(..., help="run name (see cas evaluate)"),
        out: str = typer.Option(..., "--out", "-o", help="directory for report.md, report.html, results.csv, results.png"),
        db: Optional[str] = typer.Option(None, "--db", help="SQLite file (default $CAS_HOME/cas.db)"),
        json_out: bool = typer.Option(False, "--json", help="print the written paths as JSON"),
    ) -> None:
        """Write the report of a stored evaluation run."""
        from cas.evaluate.report import write_report

        paths = write_report(run, out, db)
        if json_out:
            print_json({k: str(v) for k, v in paths.items()})
        else:
            for k, v in paths.items():
                typer.echo(f"{k:7s} {v}")


def _f(v) -> str:
    return "   –  " if v is None else f"{v:6.3f}"
