"""Opposite actions, read from a domain's descriptions: `activate` and `deactivate` where one says "on"
and the other "off", `open` and `close`. Any domain's pairs are found this way, with no list of action
names in code. Below the verifiers, so that the keyword reading can use it too."""

from __future__ import annotations

import re

from cas.domain.model import Domain

_WORD = re.compile(r"[a-z']+")
OPPOSITE_WORDS = (("on", "off"), ("open", "close"), ("activate", "deactivate"), ("lock", "unlock"), ("up", "down"))
# a state a command says to keep, as the word of `OPPOSITE_WORDS` of the action that makes it
_STATE_WORDS = {"on": "on", "running": "on", "going": "on", "lit": "on", "off": "off", "open": "open",
                "closed": "close", "shut": "close", "locked": "lock", "unlocked": "unlock"}
_OTHER = {x: y for pair in OPPOSITE_WORDS for x, y in (pair, pair[::-1])}


def _words(domain: Domain) -> dict[str, set[str]]:
    """Each action's description words and its name."""
    return domain.derived("action-words", lambda: {name: set(_WORD.findall(s.description.lower())) | {name}
                                                     for name, s in domain.actions.items()})


def opposite(domain: Domain, a: str, b: str) -> bool:
    """Two actions are opposites when they take the same parameter types and their descriptions differ
    only by on/off, open/close (read from the domain, so any domain's pairs are found)."""
    return (a, b) in _pairs(domain)


def _pairs(domain: Domain) -> frozenset[tuple[str, str]]:
    """Every ordered pair of opposite actions, read once per domain (command evidence and completion
    ask about every pair of actions for every command)."""
    return domain.derived("opposite-actions", lambda: _opposite_pairs(domain))


def _opposite_pairs(domain: Domain) -> frozenset[tuple[str, str]]:
    words = _words(domain)
    out = set()
    for a, sa in domain.actions.items():
        for b, sb in domain.actions.items():
            if a == b or not sa.params or [p.types for p in sa.params] != [p.types for p in sb.params]:
                continue
            if any((x in words[a] and y in words[b]) or (y in words[a] and x in words[b]) for x, y in OPPOSITE_WORDS):
                out.add((a, b))
    return frozenset(out)


def turned_by(domain: Domain, action: str, word: str) -> str | None:
    """The opposite of `action` whose description says `word` where `action`'s says its opposite: the
    action "the compressor on" asks for after "turn the radio off" (`switch_on` for `switch_off`, "on");
    None where there is not exactly one."""
    other = _OTHER.get(word)
    words = _words(domain)
    if other is None or action not in words or word in words[action] or other not in words[action]:
        return None
    found = [b for a, b in _pairs(domain) if a == action and word in words[b] and other not in words[b]]
    return found[0] if len(found) == 1 else None


def undoing(domain: Domain, state: str) -> frozenset[str]:
    """The actions that undo a state a command says to keep ("running": `deactivate`, the opposite of
    the action whose description says "on"; "closed": the opposite of the one that says "close")."""
    word = _STATE_WORDS.get(state)
    if word is None:
        return frozenset()
    other, words = _OTHER[word], _words(domain)
    return frozenset(b for a, b in _pairs(domain) if word in words[a] and other in words[b] and word not in words[b])


__all__ = ["OPPOSITE_WORDS", "opposite", "turned_by", "undoing"]
