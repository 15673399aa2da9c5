"""`cas translate`: the main job, a command (or a file of commands) to an action sequence."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import Optional

import typer

from cas.actions import format_sequence
from cas.cli_common import handle_errors, print_json
from cas.errors import BadInputError


def register(app: typer.Typer) -> None:
    app.command("translate")(translate)
    app.command("domain")(domain_info)


@handle_errors
def translate(
    command: Optional[str] = typer.Argument(None, help="The command, e.g. \"Bring me a soda\". Omit with --file."),
    file: Optional[Path] = typer.Option(None, "--file", "-f", help="Commands one per line ('-' for stdin); JSON Lines out."),
    domain: str = typer.Option("home", "--domain", "-d", help="Built-in domain name or path to a domain YAML file."),
    model: str = typer.Option("default", "--model", "-m", help="Model spec: default, smollm2, gemma3-270m, gguf:PATH, openai:M, anthropic:M, hf:ID; options +adapter=PATH_OR_NAME, +mode=finetuned."),
    adapter: Optional[str] = typer.Option(None, "--adapter", help="LoRA adapter (GGUF for llama.cpp, peft dir for hf)."),
    mode: str = typer.Option("pretrained", "--mode", help="pretrained (actions listed in the prompt) or finetuned."),
    constrained: bool = typer.Option(True, "--constrained/--free", help="Grammar-constrained decoding from the domain."),
    shots: int = typer.Option(1, "--shots", help="Worked examples (the domain's nearest) in the pretrained prompt."),
    entities: str = typer.Option("auto", "--entities", help="Entity source: auto, model, command or both."),
    examples: Optional[str] = typer.Option(None, "--examples", help="Retrieve worked examples from this dataset (e.g. virtualhome-eup, home-examples, or DATASET@SPLIT) instead of the domain's own."),
    examples_split: Optional[str] = typer.Option(None, "--examples-split", help="The split of --examples to use (default: train, for a dataset with splits)."),
    as_json: bool = typer.Option(False, "--json", help="Print one JSON object (with entities, raw output, removals)."),
    no_cache: bool = typer.Option(False, "--no-cache", help="Do not read or write the response cache."),
) -> None:
    """Translate a natural-language command into a human-like action sequence, one action a line."""
    from cas.domain.load import load_domain
    from cas.llm.registry import get_llm, spec_options
    from cas.pipeline.pipeline import Pipeline, PipelineConfig

    if (command is None) == (file is None):
        raise BadInputError("give either a COMMAND or --file F")
    from cas.datasets.pools import example_pool, resolve_spec
    from cas.pipeline.pipeline import config_from_options

    options = spec_options(model)[1]  # `--model smollm2+adapter=NAME+mode=edit+generators=model,keywords`
    config = config_from_options(options, PipelineConfig(mode=mode, constrained=constrained, shots=shots, entities=entities))
    pool_spec = resolve_spec(examples, examples_split) if examples else options.get("examples")
    pool = example_pool(pool_spec) if pool_spec else None
    pipeline = Pipeline(load_domain(domain), get_llm(model, adapter=adapter, use_cache=not no_cache), config,
                        examples=pool)
    if command is not None:
        result = pipeline.translate(command)
        if as_json:
            print_json(result.to_dict())
        elif result.actions:
            typer.echo(format_sequence(result.actions))
        else:
            typer.echo("cas: no action could be produced for this command", err=True)
        return
    _translate_lines(pipeline, file)


def _translate_lines(pipeline, file: Path) -> None:
    """One JSON object a line per command; a bad line gives an error record, not a stopped run."""
    from rich.progress import Progress

    from cas.errors import CasError

    if str(file) == "-":
        lines = sys.stdin.read().splitlines()
    else:
        if not file.is_file():
            raise BadInputError(f"no such file: {file}")
        lines = file.read_text(encoding="utf-8").splitlines()
    commands = [line for line in lines if line.strip()]
    with Progress(transient=True, disable=not sys.stderr.isatty()) as progress:
        task = progress.add_task("translating", total=len(commands))
        for line in commands:
            try:
                print_json(pipeline.translate(line).to_dict())
            except CasError as exc:
                if exc.exit_code != BadInputError.exit_code:
                    raise
                print_json({"command": line, "error": str(exc)})
            progress.advance(task)


@handle_errors
def domain_info(
    domain: str = typer.Argument("home", help="Built-in domain name or path to a domain YAML file."),
    as_json: bool = typer.Option(False, "--json"),
) -> None:
    """Validate a domain file and show its actions and entities."""
    from cas.domain.load import load_domain

    d = load_domain(domain)
    if as_json:
        print_json({**d.summary(), "actions": [a.signature() for a in d.actions.values()],
                    "entities": {e.name: e.type for e in d.entities.values()}})
        return
    typer.echo(f"{d.name}: {len(d.entities)} entities, {len(d.actions)} actions")
    for schema in d.actions.values():
        typer.echo(f"  {schema.signature():40s} {schema.description}")
