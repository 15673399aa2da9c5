"""A real few-step run on the embedded SmolLM2 (dequantized from its GGUF): interrupted, resumed, then
its adapter loaded in both backends. One module-scoped run keeps the training under a minute or two."""

import importlib.util
import json
from pathlib import Path

import pytest

FIXTURE = Path(__file__).parent / "data" / "tiny_virtualhome.jsonl"
_STACK = all(importlib.util.find_spec(m) for m in ("torch", "transformers", "peft"))
pytestmark = [pytest.mark.model, pytest.mark.skipif(not _STACK, reason="needs the 'train' extra")]

STEPS, STOP_AT = 4, 2


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    import torch

    from cas.finetune.presets import get_preset
    from cas.finetune.train import STATE_NAME, TrainingInterrupted, latest_checkpoint, train

    config = get_preset("smollm2-cpu").config.override(
        dataset=str(FIXTURE), steps=STEPS, batch_size=2, lora_layers=4, learning_rate=5e-3, warmup_steps=0,
        log_every=1, checkpoint_every=100, max_validation_examples=4, eval_batch_size=4)
    out = tmp_path_factory.mktemp("finetune") / "run"

    def interrupt(step, loss):
        if step == STOP_AT:
            raise KeyboardInterrupt  # what Ctrl-C raises, at a step boundary

    with pytest.raises(TrainingInterrupted, match="--resume"):
        train(config, out, progress=False, on_log=interrupt)
    checkpoint = latest_checkpoint(out)
    state = torch.load(checkpoint / STATE_NAME, map_location="cpu", weights_only=False)
    result = train(config, out, resume=True, progress=False)
    return {"config": config, "out": out, "result": result, "checkpoint": checkpoint, "state": state}


def test_interrupt_checkpoints_and_resume_finishes(run):
    result, state = run["result"], run["state"]
    assert run["checkpoint"].name == f"step-{STOP_AT:06d}" and state["step"] == STOP_AT
    assert result.steps == STEPS
    assert [s for s, _ in result.history] == list(range(1, STEPS + 1))
    assert result.history[:STOP_AT] == [tuple(h) for h in state["history"]]  # resumed, not restarted
    assert not (run["out"] / "checkpoints").exists()  # a finished run drops its resume points


def test_resume_refuses_a_changed_configuration(run, tmp_path):
    from cas.errors import BadInputError
    from cas.finetune.train import _check_resumable

    saved = run["state"]["config"]
    _check_resumable(saved, run["config"].override(steps=10))  # more steps: fine
    with pytest.raises(BadInputError, match="seed"):
        _check_resumable(saved, run["config"].override(seed=1))


def test_validation_loss_decreases(run):
    result = run["result"]
    assert result.validation_loss_initial is not None and result.validation_loss is not None
    assert result.validation_loss < result.validation_loss_initial


def test_manifest_beside_the_adapter(run):
    from cas.llm.llamacpp import hash_file
    from cas.llm.registry import _smollm2_path

    out = run["out"]
    for name in ("adapter_config.json", "adapter_model.safetensors", "adapter.gguf", "manifest.json"):
        assert (out / name).is_file(), name
    m = json.loads((out / "manifest.json").read_text())
    assert m["format"] == "cas-finetune-manifest/1"
    assert m["base_model"]["spec"] == "smollm2" and m["base_model"]["sha256"] == hash_file(_smollm2_path())
    assert m["data"]["train_split"] == "train" and m["data"]["validation_split"] == "validation"
    assert m["data"]["train_examples"] == 16 and m["data"]["validation_examples"] == 4
    assert m["steps"] == STEPS and m["resumed_at_steps"] == [STOP_AT]
    hp = m["hyperparameters"]
    assert hp["learning_rate"] == 5e-3 and hp["lora_r"] == 16 and hp["batch_size"] == 2 and hp["lora_layers"] == 4
    assert m["seeds"]["seed"] == 0
    assert m["losses"]["validation_final"] == pytest.approx(run["result"].validation_loss, abs=1e-4)
    assert m["losses"]["train_final"] is not None and len(m["losses"]["history"]) == STEPS
    assert m["code_version"]["cas"]
    assert m["files"]["adapter.gguf"]["sha256"] == hash_file(out / "adapter.gguf")
    assert m["libraries"]["torch"].startswith("2.13")


def test_adapter_loads_in_both_backends_and_changes_the_output(run):
    from cas.finetune.data import build_examples, load_pairs
    from cas.llm.base import GenerationParams
    from cas.llm.registry import get_llm

    out = run["out"]
    prompt = build_examples(load_pairs(str(FIXTURE), "validation"))[0].prompt
    params = GenerationParams(max_tokens=24, stop=("\n\n",))
    outputs = {}
    for spec, adapter in (("smollm2", None), ("smollm2", out / "adapter.gguf"), ("hf:smollm2", None), ("hf:smollm2", out)):
        llm = get_llm(spec, adapter=str(adapter) if adapter else None, use_cache=False)
        outputs[(spec, adapter is not None)] = llm.complete(prompt, params).text
        if adapter is not None:
            assert "adapter" in llm.model_id or "lora" in llm.model_id
    assert outputs[("smollm2", True)] != outputs[("smollm2", False)]
    assert outputs[("hf:smollm2", True)] != outputs[("hf:smollm2", False)]
    # The same weights in two engines (the GGUF's Q4_1 vs its float dequantization): the adapted replies
    # begin alike, which a wrong tensor mapping or q/k permutation in the export would break.
    assert outputs[("smollm2", True)][:5] == outputs[("hf:smollm2", True)][:5]
