"""Datasets: VirtualHome programs (full and critical-action form), the home reference set and Task
Traces imports, as `DatasetItem`s. Start at `load_dataset(name, split, limit)`; see docs/data.md."""

from cas.datasets.base import DatasetItem
from cas.datasets.human import human_pairs
from cas.datasets.registry import dataset_names, get_item, load_dataset

__all__ = ["DatasetItem", "dataset_names", "get_item", "human_pairs", "load_dataset"]
