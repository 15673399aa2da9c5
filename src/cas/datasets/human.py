"""Human-versus-human pairs: programs different people wrote for the same VirtualHome title.

Why: many titles have several programs ("Watch TV": 128), so the distance between two people's own
programs for one title is the ceiling a model's output is measured against (the evaluation issue holds
the metric functions; this module only yields the pairs). Bounded: at most `per_title` pairs a title,
chosen by a seeded hash ranking, so the set is small, stable and the same on every machine.
"""

from __future__ import annotations

import hashlib
from itertools import combinations

from cas.datasets.base import DatasetItem
from cas.datasets.splits import normalize_title

SEED = "cas-human-pairs-v1"


def human_pairs(variant: str = "withdoor", per_title: int = 3, form: str = "full", seed: str = SEED,
                split: str | None = None) -> list[tuple[DatasetItem, DatasetItem]]:
    """Pairs of programs sharing a (normalised) title; `form` is "full" or "eup" (critical actions)."""
    from cas.datasets.registry import load_dataset
    from cas.errors import DatasetError

    if form not in ("full", "eup"):
        raise DatasetError(f"form must be 'full' or 'eup', not '{form}'")
    name = ("virtualhome" if form == "full" else "virtualhome-eup") + f":{variant}"
    by_title: dict[str, list[DatasetItem]] = {}
    for item in load_dataset(name, split=split):
        by_title.setdefault(normalize_title(item.title), []).append(item)
    pairs = []
    for title in sorted(by_title):
        items = by_title[title]
        if len(items) < 2:
            continue
        candidates = list(combinations(items, 2))
        candidates.sort(key=lambda p: hashlib.sha256(f"{seed}\0{p[0].id}\0{p[1].id}".encode()).hexdigest())
        pairs.extend(candidates[:per_title])
    return pairs
