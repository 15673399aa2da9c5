"""The one record every dataset yields: an NL command (or several) and its human reference sequence.

Why one type: training, evaluation, the web editor and the `cas data` commands all consume datasets, and
each dataset (VirtualHome programs, their critical-action form, the home reference set, Task Traces
imports) differs only in where its fields come from.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from cas.actions import Action


@dataclass(frozen=True)
class DatasetItem:
    """One command/reference pair.

    `commands` holds the NL command(s) to translate: one description for a VirtualHome program, three
    maintainer-written commands for a home-reference sequence. `domain` is a `load_domain` spec. `initial_state` holds
    VirtualHome `initstate` facts without instance numbers: `("is_off", "computer")`,
    `("location", "chair", "home_office")`.
    """

    id: str
    title: str
    commands: tuple[str, ...]
    reference: tuple[Action, ...]
    domain: str
    initial_state: tuple[tuple[str, ...], ...] = ()
    meta: dict = field(default_factory=dict, compare=False, hash=False)

    @property
    def command(self) -> str:
        """The first command (VirtualHome: the description)."""
        return self.commands[0] if self.commands else ""

    def to_dict(self) -> dict:
        """The item's `cas-items/1` record (`cas.datasets.jsonl`, what `cas data export` writes)."""
        from cas.datasets.jsonl import item_record

        return item_record(self)


def command_key(command: str) -> str:
    """A command without case and punctuation: the form in which the data sets compare commands, so that
    "Turn on the lamp." in one set and "turn on the lamp" in another count as the same command (a pool
    that holds the command twice, or an evaluation set that shares it with a pool)."""
    return " ".join(re.findall(r"[a-z0-9]+", command.lower()))
