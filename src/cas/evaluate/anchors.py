"""Anchor "models" that give a model's numbers meaning: a ceiling, a cheap baseline and a floor.

- `anchor:human`: another person's program for the same title (VirtualHome has many per title; the home
  reference set has several sequences per task). How far two people are from each other is how far a
  model can sensibly be expected to come.
- `anchor:retrieval`: the program of the training item whose description is nearest to the command by
  TF-IDF cosine (no model at all; the training split where the dataset has one, else every other item).
- `anchor:empty`: the empty program, the trivial floor (final-state similarity 0 by construction).
"""

from __future__ import annotations

import math
import re
from collections import Counter
from dataclasses import dataclass, field

from cas.actions import Action
from cas.errors import BadInputError, DatasetError

ANCHORS = ("anchor:human", "anchor:retrieval", "anchor:empty")
_WORD = re.compile(r"[a-z0-9]+")


@dataclass
class AnchorResult:
    actions: list[Action]
    raw: dict = field(default_factory=dict)
    error: str | None = None


def is_anchor(spec: str) -> bool:
    return spec.startswith("anchor:")


class TfIdf:
    """A small TF-IDF index (smoothed idf, l2-normalised, cosine): enough for nearest-description lookup."""

    def __init__(self, documents: list[str]):
        self.tokens = [self._tokens(d) for d in documents]
        df = Counter(t for toks in self.tokens for t in set(toks))
        n = len(documents)
        self.idf = {t: math.log((1 + n) / (1 + c)) + 1.0 for t, c in df.items()}
        self.vectors = [self._vector(toks) for toks in self.tokens]

    @staticmethod
    def _tokens(text: str) -> list[str]:
        return _WORD.findall(text.lower())

    def _vector(self, toks: list[str]) -> dict[str, float]:
        tf = Counter(toks)
        vec = {t: c * self.idf.get(t, 0.0) for t, c in tf.items()}
        norm = math.sqrt(sum(v * v for v in vec.values())) or 1.0
        return {t: v / norm for t, v in vec.items() if v}

    def ranked(self, query: str) -> list[tuple[float, int]]:
        q = self._vector(self._tokens(query))
        scores = [(sum(w * doc.get(t, 0.0) for t, w in q.items()), i) for i, doc in enumerate(self.vectors)]
        return sorted(scores, key=lambda x: (-x[0], x[1]))


class EmptyAnchor:
    name = "anchor:empty"

    def predict(self, item, command: str) -> AnchorResult:
        return AnchorResult([], {"anchor": "empty"})


class HumanAnchor:
    name = "anchor:human"

    def __init__(self, pool: list):
        from cas.datasets.splits import normalize_title

        self._norm = normalize_title
        self.by_title: dict[str, list] = {}
        for item in sorted(pool, key=lambda i: i.id):
            self.by_title.setdefault(normalize_title(item.title), []).append(item)

    def predict(self, item, command: str) -> AnchorResult:
        others = [o for o in self.by_title.get(self._norm(item.title), [])
                  if o.id != item.id and o.domain == item.domain]
        if not others:
            return AnchorResult([], {"anchor": "human"}, error=f"no second human program titled '{item.title}'")
        other = others[0]
        return AnchorResult(list(other.reference), {"anchor": "human", "source_item": other.id})


class RetrievalAnchor:
    name = "anchor:retrieval"

    def __init__(self, pool: list, leave_one_out: bool):
        self.pool = [p for p in pool if p.reference]
        self.leave_one_out = leave_one_out
        self.index = TfIdf([" ".join(p.commands) for p in self.pool])

    def predict(self, item, command: str) -> AnchorResult:
        for score, i in self.index.ranked(command):
            other = self.pool[i]
            if other.domain != item.domain or (self.leave_one_out and other.id == item.id):
                continue
            return AnchorResult(list(other.reference),
                                {"anchor": "retrieval", "source_item": other.id, "score": round(score, 4)})
        return AnchorResult([], {"anchor": "retrieval"}, error="no training program to retrieve")


def make_anchor(spec: str, dataset: str, split: str | None, items: list):
    """Build an anchor for a dataset; `items` are the items under evaluation."""
    if spec == "anchor:empty":
        return EmptyAnchor()
    if spec not in ANCHORS:
        raise BadInputError(f"unknown anchor '{spec}': use {', '.join(ANCHORS)}")
    from cas.datasets.registry import load_dataset

    try:
        full = load_dataset(dataset)
    except DatasetError:
        full = list(items)
    if spec == "anchor:human":
        return HumanAnchor(full)
    if split:
        try:
            return RetrievalAnchor(load_dataset(dataset, split="train"), leave_one_out=True)
        except DatasetError:
            pass
    return RetrievalAnchor(full, leave_one_out=True)
