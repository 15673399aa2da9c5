"""Presets and the dry run: the paper's GPU configurations are built without loading any weights."""

import json

import pytest
from typer.testing import CliRunner

from cas.errors import BadInputError
from cas.finetune.presets import PHI3_TARGETS, PRESETS, TrainConfig, get_preset

pytest.importorskip("peft")


def test_paper_presets_build_without_weights():
    from cas.finetune.train import plan

    mistral = plan(get_preset("mistral-7b-qlora").config)
    assert mistral["config"]["steps"] == 1000
    assert mistral["requires_gpu"] is True
    assert mistral["quantization"].load_in_4bit and mistral["quantization"].bnb_4bit_quant_type == "nf4"
    assert set(mistral["lora"].target_modules) == {"q_proj", "k_proj", "v_proj", "o_proj", "gate_proj", "up_proj", "down_proj"}
    assert mistral["effective_batch"] == 16

    phi = plan(get_preset("phi-4-qlora").config)
    assert phi["config"]["steps"] == 2000 and phi["config"]["base"] == "microsoft/phi-4"
    assert set(phi["lora"].target_modules) == set(PHI3_TARGETS)
    assert phi["quantization"].bnb_4bit_use_double_quant


def test_cpu_preset_is_plain_lora():
    from cas.finetune.train import plan

    p = plan(get_preset("smollm2-cpu").config)
    assert p["quantization"] is None and p["requires_gpu"] is False
    assert p["config"]["base"] == "smollm2" and p["config"]["device"] == "cpu"


def test_gpu_preset_refuses_a_cpu_only_machine():
    import torch

    from cas.finetune.train import resolve_device

    if torch.cuda.is_available():
        pytest.skip("a GPU is present")
    with pytest.raises(BadInputError, match="GPU"):
        resolve_device(get_preset("phi-4-qlora").config)


def test_override_and_validation():
    cfg = get_preset("smollm2-cpu").config.override(steps=7, learning_rate=None)
    assert cfg.steps == 7 and cfg.learning_rate == PRESETS["smollm2-cpu"].config.learning_rate
    with pytest.raises(BadInputError):
        cfg.override(bogus=1)
    with pytest.raises(BadInputError):
        TrainConfig(steps=0)
    with pytest.raises(BadInputError):
        TrainConfig(dtype="int3")
    with pytest.raises(BadInputError, match="unknown preset"):
        get_preset("llama-400b")


def test_cli_dry_run_and_bad_preset():
    from cas.cli import app

    runner = CliRunner()
    result = runner.invoke(app, ["finetune", "--preset", "mistral-7b-qlora", "--dry-run"])
    assert result.exit_code == 0, result.output
    data = json.loads(result.stdout)
    assert data["config"]["qlora"] is True and data["quantization"]["bnb_4bit_quant_type"] == "nf4"
    assert data["lora"]["r"] == 16
    result = runner.invoke(app, ["finetune", "--preset", "nope"])
    assert result.exit_code == 2 and "unknown preset" in result.output
    assert "Traceback" not in result.output


def test_cli_neighbour_ranks_reach_the_config():
    from cas.cli import app

    runner = CliRunner()
    result = runner.invoke(app, ["finetune", "--preset", "smollm2-cpu-edit", "--neighbour-ranks", "3", "--dry-run"])
    assert result.exit_code == 0, result.output
    assert json.loads(result.stdout)["config"]["neighbour_ranks"] == 3
    bad = runner.invoke(app, ["finetune", "--preset", "smollm2-cpu-edit", "--neighbour-ranks", "0", "--dry-run"])
    assert bad.exit_code != 0 and "neighbour_ranks must be >= 1" in bad.output and "Traceback" not in bad.output
