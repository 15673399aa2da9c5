"""Reading files the same way everywhere: content hashes of model files, JSON Lines.

Why here, at the bottom: the llama.cpp and transformers backends, the training manifests and the
datasets all need these, and none of them should import another for it.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Iterator
from functools import lru_cache
from pathlib import Path
from typing import Any

from cas.errors import DatasetError


@lru_cache(maxsize=32)
def file_sha256(path: str, size: int, mtime: float) -> str:
    """Content hash of a file (memoised per file version: size and mtime are part of the key)."""
    digest = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def hash_file(path: str | Path) -> str:
    """The sha256 of a file, computed once per version of the file in a process."""
    st = os.stat(path)
    return file_sha256(str(path), st.st_size, st.st_mtime)


def iter_jsonl(path: str | Path) -> Iterator[tuple[int, Any]]:
    """(line number, value) for every non-blank line of a JSON Lines file; a line that is not JSON
    raises DatasetError naming the file and line."""
    path = Path(path)
    try:
        fh = path.open(encoding="utf-8")
    except OSError as exc:
        raise DatasetError(f"cannot read {path}: {exc.strerror}") from exc
    with fh:
        for n, line in enumerate(fh, 1):
            if not line.strip():
                continue
            try:
                yield n, json.loads(line)
            except json.JSONDecodeError as exc:
                raise DatasetError(f"{path}:{n}: not JSON: {exc}") from exc
