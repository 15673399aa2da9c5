"""Resolve what a model or a person names ("the Fridge", "roommates", "kitchen cabinet") to the
domain's entities: exact, then case/underscore/article/plural variants and aliases, then fuzzy.
Also finds which entities the command itself mentions, with their character spans.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from rapidfuzz import fuzz, process

from cas.domain.model import Domain

_ARTICLES = {"the", "a", "an", "your", "my", "our", "their", "his", "her", "some", "this", "that"}
FUZZY_CUTOFF = 88.0


def normalize(text: str) -> str:
    """Lowercase words, underscores and hyphens as spaces, leading articles dropped."""
    words = re.findall(r"[a-z0-9']+", text.lower().replace("_", " ").replace("-", " "))
    while words and words[0] in _ARTICLES:
        words = words[1:]
    return " ".join(words)


def _singular(phrase: str) -> str:
    words = phrase.split()
    if not words:
        return phrase
    last = words[-1]
    if last.endswith("ies") and len(last) > 4:
        last = last[:-3] + "y"
    elif last.endswith(("ches", "shes", "sses", "xes")):
        last = last[:-2]
    elif last.endswith("s") and not last.endswith("ss") and len(last) > 3:
        last = last[:-1]
    return " ".join(words[:-1] + [last])


@dataclass(frozen=True)
class Mention:
    entity: str
    start: int
    end: int
    text: str


class EntityResolver:
    """Built once per domain; `resolve` is a dictionary lookup before it is a fuzzy search."""

    def __init__(self, domain: Domain):
        self.domain = domain
        self.index: dict[str, str] = {}
        for entity in domain.entities.values():  # names first, so an alias never shadows a name
            for form in (normalize(entity.name), _singular(normalize(entity.name))):
                self.index.setdefault(form, entity.name)
        for entity in domain.entities.values():
            for alias in entity.aliases:
                for form in (normalize(alias), _singular(normalize(alias))):
                    self.index.setdefault(form, entity.name)
        self._choices = list(self.index)
        self._mention_pattern = re.compile(
            r"\b(" + "|".join(re.escape(k) for k in sorted(self._choices, key=len, reverse=True) if k) + r")\b"
        )

    def resolve(self, raw: str, fuzzy: bool = True) -> str | None:
        """The entity `raw` names, or None."""
        if raw in self.domain.entities:
            return raw
        form = normalize(raw)
        if not form:
            return None
        for candidate in (form, _singular(form)):
            if candidate in self.index:
                return self.index[candidate]
        if fuzzy:
            best = process.extractOne(form, self._choices, scorer=fuzz.ratio, score_cutoff=FUZZY_CUTOFF)
            if best is not None:
                return self.index[best[0]]
        return None

    def mentions(self, command: str) -> list[Mention]:
        """Entities named in the command text, left to right (longest name wins at each place)."""
        lowered = command.lower().replace("_", " ").replace("-", " ")
        found = []
        for m in self._mention_pattern.finditer(lowered):
            found.append(Mention(self.index[m.group(1)], m.start(), m.end(), command[m.start():m.end()]))
        return found


def resolver_for(domain: Domain) -> EntityResolver:
    return domain.derived("resolver", lambda: EntityResolver(domain))
