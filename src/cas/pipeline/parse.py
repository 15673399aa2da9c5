"""Read raw model output into raw actions, whatever form the model chose.

Accepted, mixed freely: predicate lines (`Walk(roommate)`, `say("hi")`, several per line), VirtualHome
lines (`[Walk] <roommate> (1)`), numbered or bulleted lists, JSON (`[{"name":..., "args": [...]}]` or
`{"actions": [...]}`), and free-form steps (`1. Walk to the kitchen`) whose verb post-processing maps.
Lines that are none of these are returned as `unparsed` so that post-processing can report them.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field


@dataclass(frozen=True)
class RawAction:
    verb: str
    args: tuple[str, ...]
    text: str
    free_form: bool = False  # verb and object came from prose, not from a call


@dataclass
class ParsedOutput:
    actions: list[RawAction] = field(default_factory=list)
    unparsed: list[str] = field(default_factory=list)


_VH = re.compile(r"\[\s*([A-Za-z_ ]+?)\s*\]((?:\s*<[^<>]+>\s*(?:\(\s*[\d.]+\s*\))?)*)")
_VH_OBJ = re.compile(r"<([^<>]+)>")
_CALL = re.compile(r"([A-Za-z_][A-Za-z0-9_ ]{0,40}?)\s*\(((?:[^()\"']|\"[^\"]*\"|'[^']*')*)\)")
_LIST_MARK = re.compile(r"^\s*(?:(?:step\s*)?\d+\s*[.):-]|[-*\u2022])\s*", re.IGNORECASE)
_PROSE = re.compile(r"^([A-Za-z][A-Za-z' -]{1,80}?)[.!]?$")


def parse_output(text: str) -> ParsedOutput:
    text = (text or "").strip()
    out = ParsedOutput()
    if not text:
        return out
    as_json = _parse_json(text)
    if as_json is not None:
        return as_json
    for line in text.splitlines():
        line = _LIST_MARK.sub("", line.strip()).strip().strip("`")
        if not line:
            continue
        found = _parse_line(line)
        if found:
            out.actions.extend(found)
        else:
            out.unparsed.append(line)
    return out


def _parse_line(line: str) -> list[RawAction]:
    vh = list(_VH.finditer(line))
    if vh:
        return [RawAction(m.group(1).strip(), tuple(o.strip() for o in _VH_OBJ.findall(m.group(2))), m.group(0).strip())
                for m in vh]
    calls = list(_CALL.finditer(line))
    if calls:
        return [RawAction(m.group(1).strip(), _split_args(m.group(2)), m.group(0).strip()) for m in calls]
    prose = _PROSE.match(line)
    if prose and len(line.split()) <= 12:
        words = prose.group(1).strip()
        return [RawAction(words, (), line, free_form=True)]
    return []


def _split_args(inner: str) -> tuple[str, ...]:
    args = []
    # the space after a comma is skipped first, so a quoted argument after it loses its quotes:
    # `tell(ben, "lunch is ready")` says `lunch is ready`
    for m in re.finditer(r"\s*(?:\"([^\"]*)\"|'([^']*)'|([^,]+))", inner):
        value = m.group(1) if m.group(1) is not None else m.group(2) if m.group(2) is not None else m.group(3)
        value = value.strip()
        if value:
            args.append(value)
    return tuple(args)


def _parse_json(text: str) -> ParsedOutput | None:
    candidate = text
    fence = re.search(r"```(?:json)?\s*(.*?)```", text, re.DOTALL)
    if fence:
        candidate = fence.group(1).strip()
    if not candidate.startswith(("[", "{")):
        return None
    try:
        data = json.loads(candidate)
    except ValueError:
        return None
    if isinstance(data, dict):
        data = data.get("actions") or data.get("steps") or data.get("plan") or []
    if not isinstance(data, list):
        return None
    out = ParsedOutput()
    for item in data:
        if isinstance(item, dict) and ("name" in item or "action" in item):
            name = str(item.get("name") or item.get("action"))
            raw_args = item.get("args", item.get("arguments", []))
            if isinstance(raw_args, dict):
                raw_args = list(raw_args.values())
            elif not isinstance(raw_args, list):
                raw_args = [raw_args]
            out.actions.append(RawAction(name, tuple(str(a) for a in raw_args), json.dumps(item)))
        elif isinstance(item, str):
            found = _parse_line(item)
            out.actions.extend(found) if found else out.unparsed.append(item)
        else:
            out.unparsed.append(json.dumps(item))
    return out
