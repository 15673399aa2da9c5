"""`cas translate`: the main job, a command (or a file of commands) to an action sequence."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Annotated, Optional

import typer

from cas.actions import format_sequence
from cas.cli.common import DomainOption, JsonFlag, ModelOption, command, print_json, progress_bar
from cas.errors import BadInputError, CasError
from cas.files import UTF8_BOM, decode_utf8


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""
    command(app, "translate", translate)


def translate(
    command_text: Annotated[Optional[str], typer.Argument(
        metavar="COMMAND", help="The command, e.g. \"Bring me a soda\". Omit with --file.")] = None,
    file: Annotated[Optional[Path], typer.Option(
        "--file", "-f", help="Commands one per line ('-' for stdin); JSON Lines out.")] = None,
    domain: DomainOption = "home",
    model: ModelOption = "default",
    adapter: Annotated[Optional[str], typer.Option(
        "--adapter", help="LoRA adapter (GGUF for llama.cpp, peft dir for hf).")] = None,
    mode: Annotated[str, typer.Option(
        "--mode", help="pretrained (actions listed in the prompt), finetuned (the paper's fine-tuned prompt) or edit "
                  "(the nearest --examples shown, to copy and edit).")] = "pretrained",
    constrained: Annotated[bool, typer.Option(
        "--constrained/--free", help="Grammar-constrained decoding from the domain.")] = True,
    shots: Annotated[int, typer.Option(
        "--shots", help="Worked examples (the domain's nearest) in the pretrained prompt.")] = 1,
    max_steps: Annotated[Optional[int], typer.Option(
        "--max-steps", min=1, help="The most steps a plan may have (default: the domain's max_steps, 8 unless "
                                   "it says).")] = None,
    entities: Annotated[str, typer.Option(
        "--entities", help="Entity source: auto, model, command or both.")] = "auto",
    examples: Annotated[Optional[str], typer.Option(
        "--examples", help="Retrieve worked examples from this pool: a dataset (virtualhome-eup, "
                           "home-examples), DATASET@SPLIT or a cas-items/1 JSONL file (FILE.jsonl[@SPLIT]), "
                           "instead of the domain's own.")] = None,
    examples_split: Annotated[Optional[str], typer.Option(
        "--examples-split", help="The split of --examples (default: train for a dataset with splits, every "
                                 "record of a file).")] = None,
    as_json: JsonFlag = False,
    no_cache: Annotated[bool, typer.Option("--no-cache", help="Do not read or write the response cache.")] = False,
    concurrency: Annotated[int, typer.Option(
        "--concurrency", min=1, help="With --file: commands in flight at once (model servers; a local model "
                                     "runs one at a time). Output keeps the file's order.")] = 1,
) -> None:
    """Translate a natural-language command into a human-like action sequence, one action a line
    (`--json`: one object with the entities, raw model output and removals). The command may come on
    stdin (`echo CMD | cas translate`); an empty result exits 1 with the reason."""
    from cas.datasets.pools import pipeline_from_spec, resolve_spec
    from cas.domain.load import load_domain
    from cas.pipeline.entities import as_source
    from cas.pipeline.pipeline import PipelineConfig
    from cas.pipeline.translate import as_mode
    from cas.pipeline.unknown import unknown_warning

    if command_text is None and file is None and not sys.stdin.isatty():
        command_text = _one_command_from_stdin()  # `echo "Bring me a soda" | cas translate`
    if (command_text is None) == (file is None):
        raise BadInputError("give either a COMMAND (or pipe it on stdin) or --file F")

    base = PipelineConfig(mode=as_mode(mode), constrained=constrained, shots=shots, max_steps=max_steps,
                          entities=as_source(entities))
    # `--model smollm2+adapter=NAME+mode=edit+generators=model,keywords`: the spec's options win over the flags
    pipeline = pipeline_from_spec(load_domain(domain), model, base,
                                  examples=resolve_spec(examples, examples_split) if examples else None,
                                  adapter=adapter, use_cache=not no_cache)
    if command_text is not None:
        result = pipeline.translate(command_text)
        if as_json:
            print_json(result.to_dict())
        elif result.actions:
            typer.echo(format_sequence(result.actions))
        if result.unknown_words:
            typer.echo(f"cas: warning: {unknown_warning(pipeline.domain.name, result.unknown_words)}", err=True)
        if not result.actions:
            raise CasError(f"no action could be produced for this command: {why_empty(result)}")
        return
    assert file is not None
    _translate_lines(pipeline, file, concurrency)


def _one_command_from_stdin() -> str | None:
    """Piped stdin as the COMMAND: one command, on one line (more lines are for `--file -`); None when
    stdin is empty."""
    decoded = [(n, text, problem) for n, text, problem in decode_lines(sys.stdin.buffer.read())
               if problem or text.strip()]
    bad = [f"stdin:{n}: {problem}" for n, _, problem in decoded if problem]
    if bad:
        raise BadInputError(bad[0])
    lines = [text for _, text, _ in decoded]
    if len(lines) > 1:
        raise BadInputError(f"stdin has {len(lines)} lines; for one command a line use --file - (JSON Lines out)")
    return lines[0] if lines else None


def why_empty(result) -> str:
    """Why a translation came out empty, in one line: what the model answered and what was removed."""
    raw = " ".join((result.raw.get("translation") or "").split())
    said = f"the model answered {raw[:80]!r}{'…' if len(raw) > 80 else ''}" if raw else "the model answered nothing"
    removed = "; ".join(f"{r.text} ({r.reason})" for r in result.removed[:3])
    more = f" and {len(result.removed) - 3} more" if len(result.removed) > 3 else ""
    return said + (f", and post-processing removed {removed}{more}" if removed else "")


def _translate_lines(pipeline, file: Path, concurrency: int = 1) -> None:
    """One JSON object a line per command, in the file's order; a bad line (too long, empty after
    normalising, not UTF-8) gives an error record naming its line, not a stopped run. A file and stdin
    are read the same way. Up to `concurrency` commands are in flight at once when the backend is a
    server (`concurrent`); a local engine answers one at a time behind a lock, as in `cas evaluate`."""
    import threading
    from concurrent.futures import ThreadPoolExecutor

    from cas.pipeline.unknown import unknown_warning

    source = "stdin" if str(file) == "-" else str(file)
    lines = [(n, text, problem) for n, text, problem in decode_lines(_read_input(file)) if problem or text.strip()]
    if not lines:
        raise BadInputError(f"{source} has no commands (one command a line)")
    lock = None if pipeline.llm.concurrent else threading.Lock()

    def one(numbered: tuple[int, str, str]) -> dict:
        n, line, problem = numbered
        if problem:
            typer.echo(f"cas: {source}:{n}: {problem}; skipped", err=True)
            return {"line": n, "command": line, "error": problem}
        try:
            if lock is None:
                return pipeline.translate(line).to_dict()
            with lock:
                return pipeline.translate(line).to_dict()
        except CasError as exc:
            if exc.exit_code != BadInputError.exit_code:
                raise
            return {"line": n, "command": line, "error": str(exc)}

    with progress_bar() as progress:
        task = progress.add_task("translating", total=len(lines))
        pool = ThreadPoolExecutor(max_workers=concurrency)
        try:
            for (n, _, _), record in zip(lines, pool.map(one, lines)):  # in the file's order
                print_json(record)
                if record.get("unknown_words"):  # as for one command, with the line it is about
                    typer.echo(f"cas: {source}:{n}: warning: "
                               f"{unknown_warning(pipeline.domain.name, record['unknown_words'])}", err=True)
                progress.advance(task)
        finally:
            pool.shutdown(cancel_futures=True)  # a backend error ends the run: what is queued is not started


def _read_input(file: Path) -> bytes:
    """The bytes of `file` (`-`: stdin), or a one-line BadInputError."""
    if str(file) == "-":
        return sys.stdin.buffer.read()
    if not file.is_file():
        raise BadInputError(f"no such file: {file}")
    try:
        return file.read_bytes()
    except OSError as exc:
        raise BadInputError(f"cannot read {file}: {exc.strerror}") from exc


def decode_lines(data: bytes) -> list[tuple[int, str, str]]:
    """(line number, text, problem) for every line of `data` (`cas.files.decode_utf8`: problem is ''
    for a good line); a UTF-8 byte-order mark at the start is not text."""
    return [(n, *decode_utf8(raw)) for n, raw in enumerate(data.removeprefix(UTF8_BOM).splitlines(), 1)]

