"""JSON Lines export and import of dataset items: one record a line (id, title, domain, commands,
reference as `{"name", "args"}`, initial_state, meta). `read_jsonl(write_jsonl(items))` gives the items back."""

from __future__ import annotations

import json
from pathlib import Path
from typing import IO, Iterable

from cas.datasets.base import DatasetItem
from cas.errors import DatasetError
from cas.files import iter_jsonl

FORMATS = ("jsonl",)


def item_record(item: DatasetItem) -> dict:
    record = item.to_dict()
    if item.domain == "virtualhome":
        record["description"] = item.command
    return record


def write_jsonl(items: Iterable[DatasetItem], out: IO[str]) -> int:
    n = 0
    for item in items:
        out.write(json.dumps(item_record(item), ensure_ascii=False, sort_keys=True) + "\n")
        n += 1
    return n


def read_jsonl(path: str | Path) -> list[DatasetItem]:
    items = []
    for number, record in iter_jsonl(path):
        try:
            items.append(DatasetItem.from_dict(record))
        except (ValueError, DatasetError) as exc:
            raise DatasetError(f"{path}:{number}: {exc}") from exc
    return items
