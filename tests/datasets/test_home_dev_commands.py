"""The development set of direct home commands (examples/datasets/home-dev-commands.jsonl): loadable,
maintainer-written, admissible, and apart from the data it could leak into or out of (the reference set
that is reported, the pool the default edits from, the mapped VirtualHome training split)."""

from pathlib import Path

from cas.datasets import load_dataset
from cas.datasets.base import command_key

PATH = Path(__file__).resolve().parents[2] / "examples" / "datasets" / "home-dev-commands.jsonl"


def test_it_loads_with_every_reference_action_admissible():
    items = load_dataset(str(PATH))  # the loader checks every action against the home domain
    assert len(items) >= 25 and all(i.domain == "home" and i.reference for i in items)
    assert all(len(i.commands) == 1 for i in items)
    assert len({command_key(i.commands[0]) for i in items}) == len(items)


def test_no_command_is_in_the_reference_set_the_pool_or_the_training_split():
    mine = {command_key(c) for i in load_dataset(str(PATH)) for c in i.commands}
    others = {command_key(c) for name, split in (("home-reference", None), ("home-examples", None), ("virtualhome-home", "train"))
              for i in load_dataset(name, split=split) for c in i.commands}
    assert others and not mine & others, sorted(mine & others)
