"""Which entities a counted, ordinal or generic mention means: "the second guest", "both roommates",
"the lamp" in a command that names the bedroom, "the duck".

The resolver (`cas.pipeline.resolve`) maps each mention to one entity by its words alone: "the lamp"
is whichever entity the domain gives the alias `lamp`, and "both guests" is one guest. A person's
program uses the lamp of the room they named and each of the guests. Four readings correct that. All
are derived from the domain's names and initial facts; none is written for a particular home:

- **Numbered instances** (entities named `<stem>_<n>`: `guest_1`, `guest_2`...). An ordinal just before
  the mention picks one ("the third guest" -> guest_3). "Other" or "another" picks the lowest-numbered
  one after the first that the command does not already name. A count or quantifier picks several
  ("both", "two": the first n; "each", "every", "all": every one). It counts only the mention it comes
  before: not one past a preposition or another mention ("bring two pillows to room 205" is one room).
  An ordinal whose noun is left out ("... to the first guest and the banana to the second", "the
  second one") picks from what the nearest numbered mention before it names.
- **Siblings** (entities whose names end in the same head noun: `bedroom_lamp`, `living_room_lamp`;
  `table`, `coffee_table`). Take a mention that does not spell out its entity's own name, in a command
  that also names an entity *related* to some siblings and not to the resolved one. An alias of several
  words ("the main lab", "my bedroom") spells a name of its own and is never reread. A fact of the
  domain's initial state relates two entities (`in_room bedroom_lamp bedroom`), and so does a name
  that begins with another's (`kitchen_cabinets`, `kitchen`). Such a mention means those siblings:
  all of them for a plural or quantified mention, else the first, but never one that another mention
  of the command names in words of its own ("from the storage room to the bench" names two rooms,
  though the gloves it fetches are in the storage room). A quantified plural with no such relation
  means every sibling ("both bedrooms").
- **Type names**: a type's name (or its plural) that no entity's name or alias claims, after a count
  or a quantifier, means the entities of exactly that type ("clear all the tables": every table;
  "both rooms": the first two), whatever entity the word alone was read as; these are read no further,
  but for a place named right after them with "in", "at" or "of": of every member, those the place
  relates to ("close all the cabinets in the kitchen": only the kitchen's).
  So does a head noun that the names of two or more entities end in, however short ("scan both
  boxes": `small_box`, `large_box`), and its plural needs no quantifier ("scan the boxes").
- **Head nouns**: the last word of a multi-word name (`duck` of `rubber_duck`) names that entity when
  no other entity ends in it and the word is not already a name, an alias or an action keyword. A head
  that several entities share counts only where a relation singles some out ("the cabinet in the
  kitchen").

What the command names also keeps a neighbour's other instances out of an edit (`other_instances`): a
neighbour's `approach(roommate_2)` is its own roommate, and "find your roommate" means `roommate`.

A word that names an entity and is also an action keyword, where it begins a clause (the command's
start, or after "and", "then", "please", "to", "you", a comma) and a noun phrase follows it ("Feed the
sheep some hay", "Vacuum the hallway"), is most likely the verb (`verb_mentions`); it stays a mention
(the embedded editor's answers were measured no better without it in its prompt), and the clauses'
repairs bind what the verb asks to the other entities (`cas.pipeline.coverage.unverbed`).

A mention keeps its place in the command. A mention read as several entities becomes several mentions
with the same span. `PipelineConfig.references` turns all of this off for an ablation
(docs/pipeline-settings.md).
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

from cas.domain.model import Domain
from cas.domain.names import normalize, plural, singular, singular_word
from cas.domain.pddl import init_facts
from cas.pipeline.resolve import Mention, resolver_for

ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "seventh": 7,
            "eighth": 8, "ninth": 9, "tenth": 10}
COUNTS = {"both": 2, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8}
EVERY = frozenset({"each", "every", "all"})
OTHER = frozenset({"other", "another"})
LOOKBACK = 3  # words before a mention searched for its ordinal or count ("each of the two guests")
MIN_HEAD_LETTERS = 4  # a shorter head noun ("cd", "tv") is too likely to be some other word
_NUMBERED = re.compile(r"^(.+)_(\d+)$")
_WORD = re.compile(r"[a-z']+")
_BREAK = re.compile(r"[,;.!?]")
# words that begin a phrase of their own: a count before one is not the count of what follows it
# ("bring two pillows to room 205"); "of" is not one ("both of my roommates")
_PREPOSITIONS = frozenset({"to", "into", "onto", "from", "in", "at", "on", "for", "with", "by", "near", "under",
                           "behind", "beside", "inside", "towards", "toward"})


@dataclass(frozen=True)
class ReferenceIndex:
    """What the readings need from a domain, built once (`reference_index`)."""

    numbered: dict[str, list[str]]  # stem -> its numbered entities in number order (`guest` -> guest_1, ...)
    siblings: dict[str, list[str]]  # entity -> every entity with the same head noun (itself included), domain order
    related: dict[str, frozenset[str]]  # entity -> the entities a static fact or its name relates it to
    head_words: dict[str, list[str]]  # a head noun no name or alias claims -> the entities ending in it
    one_word: frozenset[str]  # single-word names that are the head of other names too (`table`)
    # a type's name no entity's name or alias claims, and its plural -> the entities of exactly that type
    # (`tables` -> table_1, table_2, window_table), where it has two or more; and a head noun that two
    # or more names end in, however short (`boxes` -> small_box, large_box)
    group_words: dict[str, list[str]] = field(default_factory=dict)
    plural_heads: frozenset[str] = frozenset()  # those head nouns' plurals: "scan the boxes" is every box


def _stem(name: str) -> str:
    match = _NUMBERED.match(name)
    return match.group(1) if match else name


def _head(name: str) -> str:
    return singular_word(_stem(name).split("_")[-1])


def _build(domain: Domain) -> ReferenceIndex:
    names = list(domain.entities)
    numbered: dict[str, list[tuple[int, str]]] = {}
    for name in names:
        match = _NUMBERED.match(name)
        if match:
            numbered.setdefault(match.group(1), []).append((int(match.group(2)), name))
    by_head: dict[str, list[str]] = {}
    for name in names:
        if not _NUMBERED.match(name):
            by_head.setdefault(_head(name), []).append(name)
    siblings = {name: group for group in by_head.values() if len(group) > 1 for name in group}
    related: dict[str, set[str]] = {name: set() for name in names}
    for fact in init_facts(domain)[0]:  # one the loader would reject relates nothing
        args = [a for a in fact[1:] if a in related]
        for a in args:
            related[a].update(b for b in args if b != a)
    for name in names:
        for other in names:
            if other != name and name.startswith(other + "_"):
                related[name].add(other)
                related[other].add(name)
    taken = set(resolver_for(domain).index)
    keywords = {w for phrase in _keywords(domain) for w in phrase.split()}
    head_words: dict[str, list[str]] = {}
    for head, group in by_head.items():
        multi = [n for n in group if "_" in _stem(n)]
        if not multi or len(head) < MIN_HEAD_LETTERS or head in keywords:
            continue
        for form in (head, plural(head)):
            if form not in taken:
                head_words[form] = group
    one_word = frozenset(n for n in names if "_" not in n and n in siblings)
    group_words: dict[str, list[str]] = {}
    for type_name in domain.types:
        members = [n for n in names if type_name in domain.entities[n].types]
        word = normalize(type_name.replace("_", " "))
        if len(members) > 1 and " " not in word:
            for form in (word, plural(word)):
                if form not in taken:
                    group_words[form] = members
    plural_heads = set()
    for head, group in by_head.items():
        if len(group) > 1 and head not in keywords and all("_" in _stem(n) for n in group):
            for form in (head, plural(head)):
                if form not in taken and form not in group_words:
                    group_words[form] = group
            if all(_stem(n).split("_")[-1] == head for n in group):  # "boxes" of small_box; not "cabinets"
                plural_heads.add(plural(head))
    return ReferenceIndex({stem: [n for _, n in sorted(members)] for stem, members in numbered.items() if len(members) > 1},
                          siblings, {k: frozenset(v) for k, v in related.items()}, head_words, one_word, group_words,
                          frozenset(plural_heads) - taken)


def _keywords(domain: Domain) -> list[str]:
    from cas.pipeline.postprocess import postprocessor_for

    return list(postprocessor_for(domain).by_keyword)


def reference_index(domain: Domain) -> ReferenceIndex:
    return domain.derived("references", lambda: _build(domain))


def other_instances(domain: Domain, named: list[str]) -> list[str]:
    """The numbered instances of what the command names that it does not name: for `roommate`, the
    `roommate_1` and `roommate_2` a neighbour's program may use. The command chose its instance ("my
    roommate", "the second guest"), so an edit should not swap in the neighbour's."""
    numbered = reference_index(domain).numbered
    stems = {m.group(1) if (m := _NUMBERED.match(e)) else e for e in named}
    return [other for stem in stems for other in [stem, *numbered.get(stem, ())]
            if other not in named and other in domain.entities and stem in numbered]


@dataclass(frozen=True)
class _Words:
    """The command's words with their spans, for looking just before a mention."""

    spans: list[tuple[int, int, str]]
    breaks: list[int]

    @classmethod
    def of(cls, command: str, mentions: Sequence[Mention] = ()) -> _Words:
        """The words of `command`; punctuation, a preposition and the end of each of `mentions` are
        walls, since what comes before one counts something else ("two pillows to room 205")."""
        lowered = command.lower()
        spans = [(m.start(), m.end(), m.group()) for m in _WORD.finditer(lowered)]
        return cls(spans, [m.start() for m in _BREAK.finditer(lowered)]
                   + [start for start, _, word in spans if word in _PREPOSITIONS] + [m.end - 1 for m in mentions])

    def before(self, position: int, n: int = LOOKBACK) -> list[str]:
        """Up to n words right before `position`, nearest first, not across a wall."""
        wall = max((b for b in self.breaks if b < position), default=-1)
        words = [w for start, end, w in self.spans if end <= position and start > wall]
        return words[::-1][:n]


def _count(words: list[str]) -> int | str | None:
    """The nearest ordinal, count or quantifier among `words` (nearest first): an ordinal n as -n, a
    count n, "every" or "other"; None when there is none."""
    for word in words:
        if word in ORDINALS:
            return -ORDINALS[word]
        if word in COUNTS:
            return COUNTS[word]
        if word in EVERY:
            return "every"
        if word in OTHER:
            return "other"
    return None


def refine_mentions(domain: Domain, command: str, mentions: list[Mention],
                    said: Sequence[tuple[int, int]] = ()) -> list[Mention]:
    """`mentions` (the resolver's, left to right) with counted, ordinal and generic ones read as the
    entities they mean (see the module's docstring), and unclaimed head nouns added. Two passes: what
    the first reads ("both bedrooms": the bedroom and the master bedroom) is what the second relates
    the other mentions to ("the lamps" in them). A mention inside `said` (character spans of reported
    speech) relates nothing: in "announce in the main lab that the freezer door is open" the freezer
    is what is said, and does not make "the main lab" the freezer's room."""
    index = reference_index(domain)
    words = _Words.of(command, mentions)
    out = _numbered(index, words, mentions) + _head_mentions(index, command, mentions)
    out += _elliptical_ordinals(index, command, out)
    out.sort(key=lambda m: m.start)
    out, typed = _quantified_groups(index, command, words, out)

    def relating(found: list[Mention]) -> set[str]:
        return {m.entity for m in found if m.entity and not any(a <= m.start < b for a, b in said)}

    def elsewhere(mention: Mention) -> set[str]:  # what the other mentions name in words of their own
        return {m.entity for m in out if m.start != mention.start and normalize(m.text) != normalize(mention.text)}

    found = out
    for _ in range(2):
        named = relating(found)
        refined = [r for mention in out
                   for r in ([mention] if (mention.entity, mention.start) in typed
                             else _by_relation(index, words, mention, named, elsewhere(mention)))]
        found = refined
    return list(dict.fromkeys(refined))


# what may come before a verb that begins a clause, and a word that begins the noun phrase after it
_CLAUSE_OPENERS = frozenset({"and", "then", "please", "to", "you", "also", "first", "now", "just", "or"})
_PHRASE_STARTS = frozenset({"the", "a", "an", "my", "your", "our", "his", "her", "their", "its", "this", "that",
                            "these", "those", "some", "all", "every", "each", "both", "it", "them", "him", "me", "us"})


def verb_mentions(domain: Domain, command: str, mentions: Sequence[Mention]) -> list[Mention]:
    """The `mentions` that are the verb of their clause (see the module's docstring)."""
    keywords = domain.derived("keyword-forms", lambda: frozenset(normalize(k) for k in _keywords(domain)))
    lowered = command.lower()

    def is_verb(mention: Mention) -> bool:
        if normalize(mention.text) not in keywords:
            return False
        before = lowered[:mention.start].rstrip()
        previous = _WORD.findall(before)[-1:] if before and not _BREAK.search(before[-1]) else []
        following = _WORD.findall(lowered[mention.end:])[:1]
        return (not previous or previous[0] in _CLAUSE_OPENERS) and bool(following) and (
            following[0] in _PHRASE_STARTS or any(m.start > mention.end and not lowered[mention.end:m.start].strip()
                                                  for m in mentions))

    return [m for m in mentions if is_verb(m)]


def _numbered(index: ReferenceIndex, words: _Words, mentions: list[Mention]) -> list[Mention]:
    named = {m.entity for m in mentions}
    out: list[Mention] = []
    for mention in mentions:
        members = index.numbered.get(_stem(mention.entity))
        count = _count(words.before(mention.start)) if members else None
        if members is None or count is None:
            out.append(mention)
            continue
        if isinstance(count, int) and count < 0:
            picked = members[-count - 1:-count]
        elif count == "other":
            picked = [next((m for m in members[1:] if m not in named), members[-1])]
        elif count == "every":
            picked = members
        else:
            picked = members[:int(count)]
        if not picked:  # "the ninth guest" of six: keep what the words said
            out.append(mention)
            continue
        out.extend(Mention(m, mention.start, mention.end, mention.text) for m in picked)
        named.update(picked)
    return out


_ELLIPTICAL = re.compile(r"\bthe (" + "|".join(ORDINALS) + r")(?: one)?\b(?! *[a-z])|\bthe (" + "|".join(ORDINALS)
                         + r") one\b")


def _elliptical_ordinals(index: ReferenceIndex, command: str, mentions: list[Mention]) -> list[Mention]:
    """An ordinal with its noun left out ("the apple to the first guest and the banana to the second"):
    the nth instance of what the nearest numbered mention before it names, where no mention covers it."""
    out: list[Mention] = []
    for match in _ELLIPTICAL.finditer(command.lower()):
        n = ORDINALS[match.group(1) or match.group(2)]
        if any(m.start <= match.start() < m.end or match.start() <= m.start < match.end() for m in mentions):
            continue
        before = [m for m in mentions if m.end <= match.start() and _stem(m.entity) in index.numbered]
        members = index.numbered[_stem(before[-1].entity)] if before else []
        if n <= len(members):
            out.append(Mention(members[n - 1], match.start(), match.end(), command[match.start():match.end()]))
    return out


def _quantified_groups(index: ReferenceIndex, command: str, words: _Words,
               mentions: list[Mention]) -> tuple[list[Mention], set[tuple[str, int]]]:
    """`mentions` with a quantified type name read as the entities of that type: "clear all the
    tables" (every table), "serve both drinks" (the first two), whichever entity the word alone
    was read as, or none; and those read so, as (entity, start), which no later reading rereads. A
    word without a count or quantifier before it stays what it was."""
    if not index.group_words:
        return mentions, set()
    out: list[Mention] = []
    covered: set[int] = set()  # indexes of the mentions read as a group
    for match in _WORD.finditer(command.lower()):
        members = index.group_words.get(match.group())
        count = _count(words.before(match.start())) if members else None
        if count is None and match.group() in index.plural_heads:
            count = "every"  # "scan the boxes"
        if members is None or not (count == "every" or (isinstance(count, int) and count > 1)):
            continue
        at = [i for i, m in enumerate(mentions) if m.start <= match.start() < m.end]
        if any(normalize(mentions[i].text) != match.group() for i in at):
            continue  # part of a longer name ("the window table")
        picked = members if count == "every" else members[:int(count)]
        if count == "every":
            picked = _where_they_are(index, command, mentions, match.end(), picked)
        out.extend(Mention(e, match.start(), match.end(), command[match.start():match.end()]) for e in picked)
        covered.update(at)
    if not out:
        return mentions, set()
    return sorted([m for i, m in enumerate(mentions) if i not in covered] + out, key=lambda m: m.start), \
        {(m.entity, m.start) for m in out}


_WHERE_BETWEEN = re.compile(r"\s*(?:in|at|inside|of)\s+(?:the\s+|my\s+|our\s+|your\s+)?", re.I)


def _where_they_are(index: ReferenceIndex, command: str, mentions: list[Mention], end: int,
                    members: list[str]) -> list[str]:
    """Of a group read as every member ("all the cabinets"), those a static fact or name relates to the
    place the command names right after it with "in", "at" or "of" ("close all the cabinets in the
    kitchen": the kitchen's, not the living room's); every member where the place relates to none or
    to all of them."""
    place = next((m for m in mentions if m.start >= end), None)
    if place is None or not _WHERE_BETWEEN.fullmatch(command[end:place.start]):
        return members
    there = [e for e in members if place.entity in index.related.get(e, frozenset())]
    return there if there and len(there) < len(members) else members


def _head_mentions(index: ReferenceIndex, command: str, mentions: list[Mention]) -> list[Mention]:
    """Mentions of head nouns no name claims ("the duck"), where no other mention covers the word."""
    if not index.head_words:
        return []
    lowered = command.lower()
    out = []
    for match in _WORD.finditer(lowered):
        group = index.head_words.get(match.group())
        if group is None or any(m.start <= match.start() < m.end for m in mentions):
            continue
        # an ambiguous head stays unresolved ("") until a relation singles its entity out
        entity = group[0] if len(group) == 1 else ""
        out.append(Mention(entity, match.start(), match.end(), command[match.start():match.end()]))
    return out


def _by_relation(index: ReferenceIndex, words: _Words, mention: Mention, named: set[str],
                 elsewhere: set[str]) -> list[Mention]:
    """A generic mention read as the siblings a named entity relates to (module docstring); one thing
    is never read as an entity that another mention (`elsewhere`) names in words of its own: "from the
    storage room to the bench" goes from one room to another."""
    group = index.siblings.get(mention.entity) or index.head_words.get(normalize(mention.text))
    if not group:
        return [mention]
    text = normalize(mention.text)
    own = normalize(mention.entity)
    count = _count(words.before(mention.start))
    many = singular(text) != text or count == "every" or (isinstance(count, int) and count > 1)
    # A mention that spells its entity's name means that entity, unless the name is a single word that
    # other names end in and the mention is plural ("the living room tables").
    if text in (own, plural(own), singular(own)) and not (mention.entity in index.one_word and many):
        return [mention]
    # An alias of several words ("the main lab", "my bedroom") is a name too, not a generic mention.
    if " " in text and not many:
        return [mention]
    others = named - set(group)
    related = [s for s in group if index.related.get(s, frozenset()) & others]
    if not many:
        related = [s for s in related if s == mention.entity or s not in elsewhere]
    if related and (many or mention.entity not in related):
        picked = related if many else related[:1]
    elif related or (mention.entity in group and not (many and count is not None)):
        return [mention] if mention.entity in group else []
    elif many and count is not None:  # "both bedrooms", "all the lights": every sibling
        picked = list(group)
    else:  # an ambiguous head noun that nothing singles out: say nothing rather than guess
        return []
    if isinstance(count, int) and count > 1:  # "both bedrooms": as many as it says, related ones first
        picked = (picked + [s for s in group if s not in picked])[:count]
    return [Mention(s, mention.start, mention.end, mention.text) for s in picked]
