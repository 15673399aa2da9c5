"""Anchor "models" that give a model's numbers meaning: a ceiling, a cheap baseline and a floor.

- `anchor:human`: another person's program for the same title (VirtualHome has many per title; the home
  reference set has several sequences per task). How far two people are from each other is how far a
  model can sensibly be expected to come.
- `anchor:retrieval`: the program of the training item whose description is nearest to the command by
  TF-IDF cosine (no model at all; the training split where the dataset has one, else every other item).
- `anchor:empty`: the empty program, the trivial floor (final-state similarity 0 by construction).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from cas.actions import Action
from cas.errors import BadInputError, DatasetError
from cas.textindex import TfIdfIndex

ANCHORS = ("anchor:human", "anchor:retrieval", "anchor:empty")
_WORD = re.compile(r"[a-z0-9]+")


@dataclass
class AnchorResult:
    actions: list[Action]
    raw: dict = field(default_factory=dict)
    error: str | None = None


def is_anchor(spec: str) -> bool:
    return spec.startswith("anchor:")


def _words(text: str) -> list[str]:
    return _WORD.findall(text.lower())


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
        self.index = TfIdfIndex([_words(" ".join(p.commands)) for p in self.pool], unseen="ignore")

    def predict(self, item, command: str) -> AnchorResult:
        for score, i in self.index.ranked(_words(command)):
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
