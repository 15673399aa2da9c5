"""peft adapter -> llama.cpp LoRA GGUF on a synthetic Llama-shaped adapter (no model weights needed)."""

import json

import numpy as np
import pytest

from cas.errors import BadInputError

gguf = pytest.importorskip("gguf")
safetensors_numpy = pytest.importorskip("safetensors.numpy")

N_HEAD, N_KV, HIDDEN, R = 4, 2, 16, 2


def _fake_adapter(tmp_path, model_type="llama", extra=None):
    base = tmp_path / "base"
    base.mkdir()
    (base / "config.json").write_text(json.dumps({"model_type": model_type, "num_hidden_layers": 2,
                                                  "num_attention_heads": N_HEAD, "num_key_value_heads": N_KV}))
    adapter = tmp_path / "adapter"
    adapter.mkdir()
    (adapter / "adapter_config.json").write_text(json.dumps({"r": R, "lora_alpha": 8, "base_model_name_or_path": str(base),
                                                            "peft_type": "LORA"}))
    rng = np.random.default_rng(0)
    kv_out = HIDDEN * N_KV // N_HEAD
    tensors = {}
    for layer in (0, 1):
        pre = f"base_model.model.model.layers.{layer}"
        tensors[f"{pre}.self_attn.q_proj.lora_A.weight"] = rng.standard_normal((R, HIDDEN), dtype=np.float32)
        tensors[f"{pre}.self_attn.q_proj.lora_B.weight"] = rng.standard_normal((HIDDEN, R), dtype=np.float32)
        tensors[f"{pre}.self_attn.k_proj.lora_A.weight"] = rng.standard_normal((R, HIDDEN), dtype=np.float32)
        tensors[f"{pre}.self_attn.k_proj.lora_B.weight"] = rng.standard_normal((kv_out, R), dtype=np.float32)
        tensors[f"{pre}.mlp.down_proj.lora_A.weight"] = rng.standard_normal((R, 3 * HIDDEN), dtype=np.float32)
        tensors[f"{pre}.mlp.down_proj.lora_B.weight"] = rng.standard_normal((HIDDEN, R), dtype=np.float32)
    tensors.update(extra or {})
    safetensors_numpy.save_file(tensors, str(adapter / "adapter_model.safetensors"))
    return adapter, tensors


def _read(path):
    reader = gguf.GGUFReader(str(path))

    def field(name):
        f = reader.fields[name]
        value = f.parts[f.data[0]]
        return bytes(value).decode() if f.types[0] == gguf.GGUFValueType.STRING else value[0]

    return reader, field


def test_lora_gguf_layout_and_metadata(tmp_path):
    from cas.finetune.export import export_lora_gguf

    adapter, tensors = _fake_adapter(tmp_path)
    out = export_lora_gguf(adapter, tmp_path / "adapter.gguf", dtype="f32")
    reader, field = _read(out)
    assert field("general.architecture") == "llama"
    assert field("general.type") == "adapter"
    assert field("adapter.type") == "lora"
    assert field("adapter.lora.alpha") == pytest.approx(8.0)
    by_name = {t.name: t for t in reader.tensors}
    assert set(by_name) == {f"blk.{i}.{w}.weight.lora_{ab}" for i in (0, 1) for w in ("attn_q", "attn_k", "ffn_down")
                            for ab in "ab"}
    # llama.cpp's ne order is the reverse of numpy's shape: lora_a is (in, rank), lora_b (rank, out)
    assert list(by_name["blk.0.ffn_down.weight.lora_a"].shape) == [3 * HIDDEN, R]
    assert list(by_name["blk.0.ffn_down.weight.lora_b"].shape) == [R, HIDDEN]
    down_b = np.asarray(by_name["blk.1.ffn_down.weight.lora_b"].data).reshape(HIDDEN, R)
    np.testing.assert_allclose(down_b, tensors["base_model.model.model.layers.1.mlp.down_proj.lora_B.weight"])


def test_query_and_key_rows_follow_llama_cpp_permutation(tmp_path):
    """transformers' GGUF loader un-permutes q/k rows; applying it to the exported lora_b must give back
    the trained one, or the adapter would hit the wrong rotary dimensions in llama.cpp."""
    from transformers.modeling_gguf_pytorch_utils import LlamaTensorProcessor

    from cas.finetune.export import export_lora_gguf

    adapter, tensors = _fake_adapter(tmp_path)
    out = export_lora_gguf(adapter, tmp_path / "adapter.gguf", dtype="f32")
    reader, _ = _read(out)
    by_name = {t.name: t for t in reader.tensors}
    unpermute = LlamaTensorProcessor()._reverse_permute_weights
    q_b = np.asarray(by_name["blk.0.attn_q.weight.lora_b"].data).reshape(HIDDEN, R)
    k_b = np.asarray(by_name["blk.0.attn_k.weight.lora_b"].data).reshape(HIDDEN * N_KV // N_HEAD, R)
    q_trained = tensors["base_model.model.model.layers.0.self_attn.q_proj.lora_B.weight"]
    k_trained = tensors["base_model.model.model.layers.0.self_attn.k_proj.lora_B.weight"]
    assert not np.allclose(q_b, q_trained)  # the permutation did something
    np.testing.assert_allclose(unpermute(q_b, N_HEAD, N_HEAD), q_trained)
    np.testing.assert_allclose(unpermute(k_b, N_HEAD, N_KV), k_trained)


def test_f16_halves_the_file_and_models_without_permutation(tmp_path):
    from cas.finetune.export import export_lora_gguf

    adapter, tensors = _fake_adapter(tmp_path, model_type="qwen2")
    f32 = export_lora_gguf(adapter, tmp_path / "a32.gguf", dtype="f32")
    f16 = export_lora_gguf(adapter, tmp_path / "a16.gguf", dtype="f16")
    assert f16.stat().st_size < f32.stat().st_size
    reader, field = _read(f32)
    assert field("general.architecture") == "qwen2"
    q_b = np.asarray({t.name: t for t in reader.tensors}["blk.0.attn_q.weight.lora_b"].data).reshape(HIDDEN, R)
    np.testing.assert_allclose(q_b, tensors["base_model.model.model.layers.0.self_attn.q_proj.lora_B.weight"])


def test_export_refuses_what_it_cannot_convert(tmp_path):
    from cas.finetune.export import export_lora_gguf

    with pytest.raises(BadInputError, match="no adapter_model.safetensors"):
        export_lora_gguf(tmp_path, tmp_path / "x.gguf")
    adapter, _ = _fake_adapter(tmp_path / "a", extra={"base_model.model.lm_head.weight": np.zeros((2, 2), np.float32)}) \
        if (tmp_path / "a").mkdir() is None else (None, None)
    with pytest.raises(BadInputError, match="only LoRA A/B"):
        export_lora_gguf(adapter, tmp_path / "x.gguf")
    (tmp_path / "b").mkdir()
    adapter, _ = _fake_adapter(tmp_path / "b", model_type="mamba")
    with pytest.raises(BadInputError, match="no LoRA GGUF export"):
        export_lora_gguf(adapter, tmp_path / "x.gguf")
