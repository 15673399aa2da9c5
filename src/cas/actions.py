"""The typed values that cross every seam: an action, a removed action, and their text form.

An action is a name plus positional arguments. Arguments are entity names, except for free-text
parameters (what `say` says), which are written quoted: `say("you have a phone call")`.
"""

from __future__ import annotations

import json
import re
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from cas.errors import BadInputError

_IDENT = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")  # \Z, not $: "A\n" is no identifier


@dataclass(frozen=True)
class Action:
    """One step of a program: `name(args...)`. Hashable, so sequences can be compared as sets."""

    name: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.name}({', '.join(_format_arg(a) for a in self.args)})"

    def to_dict(self) -> dict:
        return {"name": self.name, "args": list(self.args)}

    @classmethod
    def from_dict(cls, data: dict) -> "Action":
        if not isinstance(data, dict) or "name" not in data:
            raise BadInputError(f"an action must be an object with a 'name': {data!r}")
        return cls(str(data["name"]), tuple(str(a) for a in data.get("args", []) or []))


@dataclass(frozen=True)
class Removal:
    """An action that post-processing (or simulation) took out, and why.

    `at`: where it was, as the number of kept actions before it in the model's output (None: not
    known), so that the editor can put a restored action back in its place.
    """

    text: str
    reason: str
    action: Action | None = field(default=None, compare=False)
    at: int | None = field(default=None, compare=False)

    def to_dict(self) -> dict:
        out: dict[str, Any] = {"text": self.text, "reason": self.reason}
        if self.action is not None:
            out["action"] = self.action.to_dict()
        if self.at is not None:
            out["at"] = self.at
        return out


def _format_arg(arg: str) -> str:
    return arg if _IDENT.match(arg) else json.dumps(arg, ensure_ascii=False)


def format_sequence(actions: list[Action], sep: str = "\n") -> str:
    """The canonical text form, one action a line by default."""
    return sep.join(str(a) for a in actions)


_CALL = re.compile(r"\s*([A-Za-z_][A-Za-z0-9_]*)\s*\(((?:[^()\"]|\"(?:[^\"\\]|\\.)*\")*)\)\s*[,;]?")
_ARG = re.compile(r"\s*(\"(?:[^\"\\]|\\.)*\"|[^,\"]+?)\s*(?:,|$)")


def action_key(action: Action) -> tuple:
    """An action as the measures compare it: its name and arguments (free text as given; callers that
    compare free text as equal erase it first)."""
    return (action.name, *action.args)


def levenshtein(a: Sequence[Action], b: Sequence[Action]) -> int:
    """Insertions, deletions and substitutions (of whole actions) turning one program into the other.

    The evaluation's Levenshtein measure, kept here beside the actions so that training (which may not
    import the evaluator) measures programs by the same rule."""
    from rapidfuzz.distance import Levenshtein  # lazily: 20+ ms that no other command needs at start-up

    return int(Levenshtein.distance([action_key(x) for x in a], [action_key(x) for x in b]))


def parse_sequence(text: str) -> list[Action]:
    """Parse the canonical form (`a(x) b(y, z) say("hi")`, separated by spaces, commas or lines).

    This is the strict reader for sequences a user types (`cas score`, the API); model output goes
    through the lenient parser in `cas.pipeline.parse` instead.
    """
    actions: list[Action] = []
    pos = 0
    text = text.strip()
    while pos < len(text):
        m = _CALL.match(text, pos)
        if not m:
            raise BadInputError(f"cannot read an action at: {text[pos:pos + 40]!r}; expected name(arg, ...)")
        actions.append(Action(m.group(1), _split_args(m.group(2))))
        pos = m.end()
    return actions


def _split_args(inner: str) -> tuple[str, ...]:
    inner = inner.strip()
    if not inner:
        return ()
    args = []
    for m in _ARG.finditer(inner):
        token = m.group(1)
        if not token:
            continue
        if token.startswith('"'):
            try:
                args.append(json.loads(token))
            except json.JSONDecodeError as exc:  # a quoted argument with a bad escape, e.g. "\x"
                raise BadInputError(f"cannot read the quoted argument {token[:40]!r}: {exc.msg}") from exc
        else:
            args.append(token.strip())
    return tuple(args)
