"""Adapters that ship with the package, each in its own folder with its manifest.

    from cas.llm.adapters import adapter_path
    get_llm("smollm2", adapter=str(adapter_path("smollm2-virtualhome")))                 # llama.cpp LoRA GGUF
    get_llm("hf:smollm2", adapter=str(adapter_path("smollm2-virtualhome", "peft")))      # peft directory
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from cas.errors import BadInputError


def _root() -> Path:
    return Path(str(resources.files("cas.llm.adapters")))


def shipped_adapters() -> list[str]:
    return sorted(p.name for p in _root().iterdir() if p.is_dir() and (p / "manifest.json").is_file())


def adapter_path(name: str, kind: str = "gguf") -> Path:
    """The GGUF file (`kind="gguf"`) or the peft directory (`kind="peft"`) of a shipped adapter."""
    folder = _root() / name
    if not (folder / "manifest.json").is_file():
        raise BadInputError(f"no shipped adapter '{name}': available: {', '.join(shipped_adapters()) or 'none'}")
    if kind == "gguf":
        return folder / "adapter.gguf"
    if kind == "peft":
        return folder
    raise BadInputError("kind must be gguf or peft")
