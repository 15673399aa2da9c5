"""Pools of worked examples named by a dataset and a split (`virtualhome-eup@train`).

The pipeline retrieves its worked examples (and, in edit mode, the programs a fine-tuned model edits)
from a pool; by default the domain's own examples. A model spec's `+examples=DATASET@SPLIT` and
`cas translate --examples` name a dataset split instead, such as the training split a model was
fine-tuned on, so inference sees the neighbours training showed.
"""

from __future__ import annotations

from functools import lru_cache

from cas.domain.model import Example
from cas.errors import DatasetError


@lru_cache(maxsize=8)
def _pool(name: str, split: str | None) -> list[Example]:
    from cas.datasets.registry import load_dataset
    from cas.pipeline.examples import examples_from_items

    pool = examples_from_items(load_dataset(name, split=split))
    if not pool:
        raise DatasetError(f"the example pool '{name}{'@' + split if split else ''}' is empty")
    return pool


def example_pool(spec: str) -> list[Example]:
    """`virtualhome-eup@train` -> the split's items as worked examples (first command, reference); a
    VirtualHome dataset named without a split gives its `train` split. The same list object for the same spec, so the pipeline's retrieval index is built once."""
    name, _, split = spec.partition("@")
    if not name:
        raise DatasetError(f"bad example pool '{spec}': use DATASET or DATASET@SPLIT")
    from cas.datasets.registry import VH_NAMES, parse_name

    if not split and parse_name(name)[0] in VH_NAMES:
        split = "train"  # a dataset with splits lends its training split, never what is evaluated
    return _pool(name, split or None)
