"""`cas finetune`: LoRA / QLoRA on description -> program pairs (thin wrapper over `cas.finetune`)."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Annotated, Optional

import typer

from cas.cli.common import JsonFlag, NoProgressFlag, command, print_json
from cas.errors import BadInputError
from cas.finetune.presets import PRESETS


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""
    command(app, "finetune", finetune)
    command(app, "finetune-export", finetune_export)


def _default_out(preset: str, base: str, dataset: str, steps: int) -> Path:
    from cas.settings import cas_home

    slug = re.sub(r"[^A-Za-z0-9._-]+", "-", f"{base}-{Path(dataset).stem}-{steps}").strip("-")
    return cas_home() / "finetune" / slug


def finetune(
    base: Annotated[Optional[str], typer.Option("--base", help="Base model: smollm2 (embedded GGUF, dequantized once), "
                                       "gguf:PATH, a local transformers directory or a locally cached Hugging Face id. "
                                       "Default: the preset's.")] = None,
    dataset: Annotated[Optional[str], typer.Option("--dataset", help="A registered dataset (virtualhome), a cas-items/1 JSONL file "
                                          "(cas data export; docs/data.md), or several comma-separated. Default: the preset's.")] = None,
    steps: Annotated[Optional[int], typer.Option("--steps", help="Optimizer steps (default: the preset's).")] = None,
    qlora: Annotated[bool, typer.Option("--qlora", help="4-bit NF4 base weights (bitsandbytes): the paper's QLoRA; meant for a GPU.")] = False,
    preset: Annotated[str, typer.Option("--preset", help="One of: " + ", ".join(PRESETS) + " (docs/finetuning.md).")] = "smollm2-cpu",
    out: Annotated[Optional[Path], typer.Option("--out", help="Output directory (default: $CAS_HOME/finetune/<base>-<dataset>-<steps>).")] = None,
    resume: Annotated[bool, typer.Option("--resume", help="Continue the interrupted run in --out from its last checkpoint.")] = False,
    learning_rate: Annotated[Optional[float], typer.Option("--lr", help="Peak learning rate.")] = None,
    batch_size: Annotated[Optional[int], typer.Option("--batch-size", help="Examples per micro-batch.")] = None,
    seed: Annotated[Optional[int], typer.Option("--seed", help="Seed of the data order, LoRA init and dropout.")] = None,
    max_train: Annotated[Optional[int], typer.Option("--max-train", help="Use only the first N training pairs.")] = None,
    max_validation: Annotated[Optional[int], typer.Option("--max-validation", help="Validation loss over the first N pairs.")] = None,
    neighbour_ranks: Annotated[Optional[int], typer.Option("--neighbour-ranks", help="Edit prompt: train each pair once with each "
                                                          "of its N nearest neighbours, as the pipeline's N edits show them.")] = None,
    copy_neighbours: Annotated[bool, typer.Option("--copy-neighbours", help="Edit prompt: also train each pair once with the "
                                                  "training program nearest to its own shown, so the model learns to keep "
                                                  "a neighbour that fits.")] = False,
    dry_run: Annotated[bool, typer.Option("--dry-run", help="Print the configuration (LoRA with the layers it adapts, quantization, "
                                                            "whether the base model is here) and the training data it would read "
                                                            "(counts, the first example), without loading weights.")] = False,
    no_progress: NoProgressFlag = False,
    as_json: JsonFlag = False,
) -> None:
    """Fine-tune a model with LoRA on description -> program pairs; writes the peft adapter, its llama.cpp
    LoRA GGUF and a manifest, then tells how to use them (`cas translate --adapter ... --mode finetuned`, or
    `--mode edit` with the pool it was trained on; `--json`: the result as one object)."""
    from cas.finetune.presets import get_preset

    config = get_preset(preset).config.override(
        base=base, dataset=dataset, steps=steps, qlora=True if qlora else None, learning_rate=learning_rate,
        batch_size=batch_size, seed=seed, max_train_examples=max_train, max_validation_examples=max_validation,
        neighbour_ranks=neighbour_ranks, copy_neighbours=True if copy_neighbours else None)
    if dry_run:
        from cas.finetune.train import plan

        p = plan(config)
        from cas.finetune.data import data_summary

        print_json({"config": p["config"], "base_model": p["base_model"], "layers": p["layers"], "lora": _jsonable(p["lora"]),
                    "quantization": _jsonable(p["quantization"]), "effective_batch": p["effective_batch"],
                    "requires_gpu": p["requires_gpu"], "data": data_summary(config)})
        b = p["base_model"]
        typer.echo(f"base model {b['base']}: {'present' if b['present'] else 'NOT PRESENT'}"
                   f"{' at ' + b['where'] if b['present'] else ''} ({b['note']}); LoRA adapts {p['layers']['summary']}",
                   err=True)
        return
    from cas.finetune.train import train

    out_dir = out or _default_out(preset, config.base, config.dataset, config.steps)
    result = train(config, out_dir, resume=resume, progress=not no_progress)
    summary = {
        "out": str(result.out_dir), "steps": result.steps, "train_loss": result.train_loss,
        "validation_loss_initial": result.validation_loss_initial, "validation_loss": result.validation_loss,
        "gguf": str(result.gguf_path) if result.gguf_path else None, "manifest": str(result.manifest_path),
        "seconds": round(result.seconds, 1),
    }
    if as_json:
        print_json(summary)
        return
    typer.echo(f"trained {result.steps} steps in {result.seconds / 60:.1f} min: train loss {_fmt(result.train_loss)}, "
               f"validation loss {_fmt(result.validation_loss_initial)} -> {_fmt(result.validation_loss)}")
    typer.echo(f"adapter:  {result.out_dir}  (manifest.json beside it)")
    # an edit adapter needs the prompt it was trained on: its neighbours from the pool it was trained on
    from cas.finetune.data import training_pool_spec

    prompt = (f"--mode edit --examples {training_pool_spec(config.dataset, config.train_split)}" if config.prompt == "edit"
              else "--mode finetuned")
    if result.gguf_path:
        typer.echo(f"use it:   cas translate --model {config.base} --adapter {result.gguf_path} {prompt} \"...\"")
    typer.echo(f"      or: cas translate --model hf:{config.base} --adapter {result.out_dir} {prompt} \"...\"")


def finetune_export(
    adapter: Annotated[Path, typer.Argument(help="A peft adapter directory (adapter_config.json, adapter_model.safetensors).")],
    out: Annotated[Optional[Path], typer.Option("--out", help="The LoRA GGUF to write (default: ADAPTER/adapter.gguf).")] = None,
    base_dir: Annotated[Optional[Path], typer.Option("--base-dir", help="The base model's transformers directory (for its config.json).")] = None,
    dtype: Annotated[str, typer.Option("--dtype", help="f16 or f32.")] = "f16",
) -> None:
    """Convert a peft LoRA adapter into a llama.cpp LoRA GGUF (for `--model smollm2 --adapter FILE`)."""
    from cas.finetune.export import export_lora_gguf

    if dtype not in ("f16", "f32"):
        raise BadInputError("--dtype must be f16 or f32")
    path = export_lora_gguf(adapter, out or adapter / "adapter.gguf", base_dir=base_dir, dtype=dtype)
    typer.echo(str(path))


def _fmt(value: float | None) -> str:
    return "-" if value is None else f"{value:.3f}"


def _jsonable(obj):
    if obj is None:
        return None
    data = obj.to_dict() if hasattr(obj, "to_dict") else dict(vars(obj))
    return json.loads(json.dumps(data, default=lambda v: sorted(v) if isinstance(v, (set, frozenset)) else str(v)))
