"""The one record every dataset yields: an NL command (or several) and its human reference sequence.

Why one type: training, evaluation, the web editor and the `cas data` commands all consume datasets, and
each dataset (VirtualHome programs, their critical-action form, the home reference set, Task Traces
imports) differs only in where its fields come from.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from cas.actions import Action
from cas.errors import DatasetError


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
        """The export record (`cas data export`): JSON-ready, round-trips through `from_dict`."""
        return {
            "id": self.id,
            "title": self.title,
            "domain": self.domain,
            "commands": list(self.commands),
            "reference": [a.to_dict() for a in self.reference],
            "initial_state": [list(f) for f in self.initial_state],
            "meta": self.meta,
        }

    @classmethod
    def from_dict(cls, data: dict) -> "DatasetItem":
        try:
            return cls(
                id=str(data["id"]),
                title=str(data.get("title", "")),
                commands=tuple(str(c) for c in data.get("commands", [])),
                reference=tuple(Action.from_dict(a) for a in data.get("reference", [])),
                domain=str(data["domain"]),
                initial_state=tuple(tuple(str(x) for x in f) for f in data.get("initial_state", [])),
                meta=dict(data.get("meta") or {}),
            )
        except (KeyError, TypeError, AttributeError) as exc:
            raise DatasetError(f"not a dataset record (needs id, domain, commands, reference): {exc}") from exc
