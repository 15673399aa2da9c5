"""Resolve what a model or a person names ("the Fridge", "two apples", "knives", "kitchen cabinet") to
the domain's entities: exact, then case/underscore/article/quantity/plural variants and aliases, then
fuzzy. Also finds which entities the command itself mentions, with their character spans. The forms of
a name (normal form, plural, singular) come from `cas.domain.names`, which the loader's checks use too.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from rapidfuzz import fuzz, process

from cas.domain.model import Domain
from cas.domain.names import drop_quantity, inflections, normalize, singular

FUZZY_CUTOFF = 88.0


@dataclass(frozen=True)
class Mention:
    entity: str
    start: int
    end: int
    text: str


def blanked(text: str, spans: Iterable[tuple[int, int]]) -> str:
    """`text` with each character span (start, end) turned to spaces, every other offset where it was:
    what a command reports, or the words that name entities, read as no words."""
    for start, end in spans:
        text = text[:start] + " " * (end - start) + text[end:]
    return text


class EntityResolver:
    """Built once per domain; `resolve` is a dictionary lookup before it is a fuzzy search."""

    def __init__(self, domain: Domain):
        self.domain = domain
        self.index: dict[str, str] = {}
        entities = list(domain.entities.values())
        names = [(e.name, normalize(e.name, drop_articles=False)) for e in entities]
        words = [(e.name, normalize(w, drop_articles=False)) for e in entities for w in (*e.aliases, *e.plurals)]
        bare = [(name, normalize(form)) for name, form in words]  # "the fridge" -> "fridge"
        # What the file writes comes before what is derived from it, names before aliases: an alias never
        # shadows a name, and a derived plural or singular (`glasses` of glass) never shadows a written word.
        layers = [names, words, bare,
                  [(n, f) for n, form in names for f in inflections(form)],
                  [(n, f) for n, form in bare for f in inflections(form)]]
        for layer in layers:
            for name, form in layer:
                if form:
                    self.index.setdefault(form, name)
        self._choices = list(self.index)
        self._mention_pattern = re.compile(
            r"\b(" + "|".join(re.escape(k) for k in sorted(self._choices, key=len, reverse=True) if k) + r")\b"
        )

    def resolve(self, raw: str, fuzzy: bool = True) -> str | None:
        """The entity `raw` names ("the Fridge", "two apples", "knives"), or None."""
        if raw in self.domain.entities:
            return raw
        form = normalize(raw)
        if not form:
            return None
        counted = drop_quantity(form)
        for candidate in dict.fromkeys((normalize(raw, drop_articles=False), form, counted, singular(counted))):
            if candidate in self.index:
                return self.index[candidate]
        if fuzzy:
            best = process.extractOne(counted, self._choices, scorer=fuzz.ratio, score_cutoff=FUZZY_CUTOFF)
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
