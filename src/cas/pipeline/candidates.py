"""Candidate programs for one command, from several generators, for the verifiers to choose among.

One greedy pass of a small model is often wrong in ways a check can see (the opposite verb, a dropped
clause, speech that repeats the command). So the pipeline can produce several candidates and let
`cas.pipeline.verifiers` pick one:

- `model`: the model's translation (one per retrieved neighbour in edit mode: `model_candidates`).
- `retrieval`: the programs of the nearest worked examples, with their entities swapped for the
  command's where the types agree (a neighbour that makes coffee in the kitchen, for a command naming
  the living room, moves to the living room).
- `keywords`: the command read clause by clause against the domain's action keywords and entity names,
  with no model at all: the paper's keyword post-processing applied to the command itself. What a
  speech verb reports (`cas.pipeline.reported`) is what its step says, and names no entity to act on.

Every generator returns domain actions only (grounded through the same post-processor as the model's
output), so any of them can be chosen without further checks.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from cas.actions import Action, Removal
from cas.domain.model import ActionSchema, Domain, Example
from cas.pipeline.done import done_report
from cas.pipeline.pairs import turned_by
from cas.pipeline.postprocess import negation_at, postprocessor_for
from cas.pipeline.reported import ADDRESSEES, PLACEHOLDERS, TELLING, Report, courtesy_words, report_words, reported_speech, speech_actions
from cas.pipeline.resolve import Mention, resolver_for
from cas.pipeline.wording import comes_from, only_after, preposition_before

GENERATORS = ("model", "retrieval", "keywords", "template")  # template: cas.pipeline.templates


@dataclass(frozen=True)
class Candidate:
    """One proposed program and where it came from."""

    source: str  # "model", "model@2" (the second neighbour's edit), "retrieval@1", "keywords"
    actions: tuple[Action, ...]
    removed: tuple[Removal, ...] = ()
    raw: str = ""
    scores: dict[str, float] = field(default_factory=dict, compare=False)

    def to_dict(self) -> dict:
        return {"source": self.source, "actions": [str(a) for a in self.actions], "scores": self.scores}


def entity_args(domain: Domain, actions) -> list[str]:
    """The entity arguments of a program, in order, repeats kept (free text left out)."""
    return [arg for action in actions for arg in action.args if arg in domain.entities]


# --- retrieval ---------------------------------------------------------------------------------------
def substitute_entities(domain: Domain, actions: tuple[Action, ...], command_entities: list[str]) -> tuple[Action, ...]:
    """Swap each entity of a neighbour's program that the command does not name for an unused entity the
    command names that shares a type with it (first come, first served). Free text and matching entities stay."""
    used = {a for action in actions for a in action.args}
    spare = [e for e in command_entities if e not in used]
    mapping: dict[str, str] = {}
    for action in actions:
        for arg in action.args:
            if arg in mapping or arg in command_entities or arg not in domain.entities:
                continue
            match = next((e for e in spare if domain.share_type(arg, e)), None)
            if match is not None:
                mapping[arg] = match
                spare.remove(match)
    if not mapping:
        return actions
    return tuple(Action(a.name, tuple(mapping.get(arg, arg) for arg in a.args)) for a in actions)


def retrieval_candidates(domain: Domain, examples: list[Example], command_entities: list[str], k: int) -> list[Candidate]:
    """The programs of the k nearest examples (`examples` is nearest-last, as the prompt shows them)."""
    out = []
    for rank, example in enumerate(reversed(examples[-k:] if k else []), 1):
        actions = substitute_entities(domain, tuple(example.actions), command_entities)
        out.append(Candidate(f"retrieval@{rank}", actions, raw=example.command))
    return out


# --- keywords ----------------------------------------------------------------------------------------
# "after"/"before" inside a sentence begins a clause of its own where a subject or an -ing verb follows
# ("return to the dock after putting the buffer away"; not "put the cup down before the plate"): the
# cut is before the word, which stays with its clause, so its order can be read (`clause_order`)
_SUBORDINATE = r"(?=\b(?:before|after)\s+(?:you|we|i|they|he|she|it|[a-z]+ing)\b)"
_CLAUSE_BREAK = re.compile(r"[,;.!?]|\b(?:and then|and|but|then|after that|afterwards|next|finally|also)\b|"
                           + _SUBORDINATE, re.I)
_SENTENCE_END = re.compile(r"[.!?;]")
PRONOUNS = frozenset({"it", "them", "him", "her", "that", "this", "those", "these", "one"})  # words that stand for what an earlier part named
# a possessive after the verb points back too: "seat the guests at table one and take their order" is
# table one's order
POSSESSIVES = frozenset({"their", "his", "her", "its"})
_WORD = re.compile(r"[A-Za-z']+")
# words that may stand between a particle verb's parts in one clause ("turn the living room lamp off"); the
# editor's reading of parts keeps to 3 (cas.pipeline.parts), since it reads a part beside the program's steps
PARTICLE_GAP = 5


def clause_spans(command: str) -> list[tuple[int, int]]:
    """The (start, end) character spans of the command's clauses: cut at punctuation and connectives
    ("turn off the lamp and vacuum the room"), surrounding spaces trimmed, empty parts left out."""
    spans, start = [], 0
    for cut in [*_CLAUSE_BREAK.finditer(command), None]:
        end = cut.start() if cut else len(command)
        text = command[start:end]
        if text.strip():
            lead = len(text) - len(text.lstrip())
            spans.append((start + lead, start + len(text.rstrip())))
        start = cut.end() if cut else end
    return spans


def clause_order(command: str, spans: list[tuple[int, int]] | None = None) -> list[int]:
    """The command's clauses (`clause_spans`, or `spans` of it) in the order their steps happen: a
    clause that begins a sentence with "before" comes after the clause that follows it in that
    sentence ("before you vacuum the hall, close the door": close, then vacuum), and one with "after"
    inside a sentence before the clause it follows ("return to the dock after putting the buffer
    away": put away, then return). Elsewhere, the order of the words."""
    spans = clause_spans(command) if spans is None else spans
    order = list(range(len(spans)))

    def opens(k: int, word: str) -> bool:
        return command[spans[k][0]:spans[k][1]].lower().split(maxsplit=1)[:1] == [word]

    def same_sentence(k: int) -> bool:  # clauses k and k + 1
        return not _SENTENCE_END.search(command[spans[k][1]:spans[k + 1][0]])

    k = 0
    while k + 1 < len(spans):
        first = k == 0 or not same_sentence(k - 1)
        if (opens(k, "before") and first and same_sentence(k)) or (opens(k + 1, "after") and same_sentence(k)):
            at = order.index(k)
            order[at], order[at + 1] = order[at + 1], order[at]
            k += 2
            continue
        k += 1
    return order


def clauses(command: str) -> list[str]:
    """The command's clauses as text (`clause_spans`)."""
    return [command[a:b] for a, b in clause_spans(command)]


def keyword_candidate(domain: Domain, command: str) -> Candidate:
    """Each clause's first keyword (or, where it has none, its first keyword of several words with its
    object between them: "turn the lights off"), bound to the entities the clause names (by type), to a pronoun's
    antecedent from an earlier clause, or, for speech, to what the clause reports ("tell the chef that
    table two wants a salad": `say("table two wants a salad")`), else to its remaining words. A verb
    none of whose actions can take what its clause names is read as the action that takes the same
    first thing and all of those ("bring it to reception" where `bring` only gives to a person:
    `put_down(package, reception)`; `_same_object_actions`), or as the one action that takes them all
    ("find the intern and bring her to the meeting room": `escort`; `_only_fitting`), or, where no such
    action takes them all, as the action that takes the thing alone ("bring a coffee to the manager"
    where nothing gives to a person: `pick_up(coffee)`); a fetch verb that sends its thing "to" a place
    is the kin that takes both (`_sent_on`), and a clause with no verb the domain knows that names two
    things or more is the one action that takes them all. Addressees joined by "and" are each told what
    the report after the last says (`_report_after`). A clause whose verb comes after a negation
    ("don't turn on the lamp") makes no step. A pronoun may stand for whom a possessive inside a
    mention names ("go to Ben's office and ask him ..."). The clauses' steps come in the order they
    happen (`clause_order`)."""
    post = postprocessor_for(domain)
    resolver = resolver_for(domain)
    # the actions a verb of going may be: those the domain reads "go" as, read once per domain
    going = domain.derived("going-actions", lambda: frozenset(
        s.name for f in post.keywords_at(["go"], 0)[1] for s in post.candidates(f)))
    named = resolver.mentions(command)
    reports = reported_speech(domain, command, named)
    actions: list[Action] = []
    recent: list[str] = []  # entities named so far, most recent last (pronoun antecedents)
    # a clause whose verb found no entities to bind ("put the buffer"), and what it named, for the next
    # clause of entities alone to complete ("... and the sample rack in the freezer")
    pending: tuple[list[list], list[Mention]] | None = None
    spans = clause_spans(command)
    # what the command names only as where things come from ("from the mail room"): no pronoun's place
    sources = frozenset(only_after(command, named, "from"))
    made_by: list[int] = []  # the clause each step was read from, for `clause_order`
    last_done: list[str] = []  # the words, from its verb on, of the last clause that is no speech
    for index, (start_at, end_at) in enumerate(spans):
        made_by.extend([index - 1] * (len(actions) - len(made_by)))
        clause = command[start_at:end_at]
        if any(r.start < start_at and end_at <= r.end for r in reports):
            continue  # said in a report an earlier clause began ("that Ben | and Anna are waiting")
        said = _report_in(reports, start_at, end_at) or _report_after(reports, command, end_at, named)
        # the verb is looked for before what is said ("... know the kitchen closes": no `close`)
        tokens = [m for m in _WORD.finditer(clause) if said is None or start_at + m.start() < said.start]
        words = [m.group().lower() for m in tokens]
        mentions = [m for m in resolver.mentions(clause)
                    if said is None or not said.start <= start_at + m.start < said.end]
        split = post.split_keywords(words, PARTICLE_GAP) if said is None else []
        readings: list[tuple[int, list[str]]] = []  # (length, forms), the one to try first first
        start = 0
        for start in range(len(words)):  # a particle verb with its object between begins at its verb ("turn the lights off")
            readings = post.readings_at(words, start, split)
            if readings:
                break
        start, readings = _past_going(post, going, words, tokens, mentions, start, readings, split)
        negated = negation_at(words)
        if readings and negated is not None and negated < start:  # "don't turn on the lamp": no step
            pending = None
            recent.extend(_named_with_owners(resolver, mentions))
            continue
        if not readings and said is None:
            joined = _completed(domain, pending, mentions, clause)  # "put the buffer and the sample rack in the freezer"
            gapped = joined or [step for step in [_gapped(domain, actions, mentions, clause)] if step is not None]
            if not gapped and len({m.entity for m in mentions}) > 1 and negation_at(words) is None:
                # a verb the domain does not know ("bring towels to the housekeeper" where nothing's keyword
                # is "bring"), or none ("a coffee and a wine | to the window table", the verb "take ... to"
                # cut off at "and"): the one action that takes everything the clause names
                gapped = [step for step in [_only_fitting(domain, [], mentions, "", recent, None)] if step is not None]
            for step in gapped:  # "... and the blue block on the yellow block"
                if not actions or step != actions[-1]:
                    actions.append(step)
            pending = None if joined else pending
            recent.extend(_named_with_owners(resolver, mentions))
            continue
        pending = None
        tried: list[list] = []
        action = None
        # what a pronoun object ("put it on ...") stands for: the same whichever reading binds
        lead = _object_pronoun(words, tokens, start, mentions) and (_object_of(domain, actions) or
                                                                    next(reversed(recent), None))
        for length, forms in readings or [(0, [])]:
            # a report with no keyword before it is the domain's first speech action ("let them know ...")
            schemas = post.candidates(forms[0]) if forms else [domain.actions[n] for n in speech_actions(domain)[:1]]
            tail = " ".join(words[start + length:]) if forms else ""
            # what follows whom it is said to; where nothing does ("then tell the chef"), the clause's
            # words still make the step
            spoken = " ".join(words[_after_addressee(tokens, mentions, start + length):
                                    _before_addressee(tokens, mentions) if said is None else None]) if forms else ""
            after_whom = _speech(spoken)
            # a courtesy says its own words before what it is for ("thank you for cleaning the kitchen")
            speech = " ".join([*courtesy_words(said), *report_words(said)]).lower() if said is not None \
                else after_whom or _speech(tail)
            content = after_whom.split()
            if said is None and forms and ((not content and forms[0].split()[0] in TELLING)
                                           or (content and set(content) <= PLACEHOLDERS)):
                # "clear table 1 and tell the manager", "... and report it": nothing to tell but that the
                # step before is done (cas.pipeline.done)
                speech = done_report(last_done, to_speaker=any(w in ("me", "us") for w in words[start:])) or speech
            # a possessive inside the keyword ("take their order"), or, where no keyword comes before the
            # report, a pronoun for whom it is said to ("let them know ...")
            refers = any(w in POSSESSIVES for w in words[start + 1:start + max(length, 1)]) if forms \
                else any(w in PRONOUNS for w in words)
            action = _bind_clause(domain, schemas, _sources_last(clause, mentions), tail, recent, speech,
                                  lead or None, refers, sources)
            if action is not None:
                break
            tried.append(schemas)
        if action is not None and said is None:
            # "take them to the shipping area" where "take" only picks up: the action that takes the same
            # thing and where the clause sends it (`place(tape, shipping_area)`)
            action = _sent_on(domain, action, clause, mentions, tail, recent, lead or None) or action
        if action is None and said is None and tried and mentions:
            # "bring it to reception" where `bring` only gives to a person: the action that takes the same
            # thing and, instead, what the clause names (`put_down(package, reception)`)
            # (where the thing comes from is no parameter of the step: "bring the package from the mail
            # room to Anna's office" is `drop_off(package, office_a)`, "bring the markers from the supply
            # closet" no `drop_off(markers, supply_closet)`)
            kept = [m for m in mentions if not comes_from(clause, m)] or mentions
            action = _bind_all(domain, _same_object_actions(domain, tried[0]), kept, tail, recent, lead or None)
            if action is None and (lead or len({m.entity for m in kept}) > 1):
                # "find the intern and bring her to the meeting room": the one action that takes her and
                # the place (`escort(intern, meeting_room)`); "take a coffee to the window table" where
                # "take ... to" seats a person: `serve(coffee, window_table)`
                action = _only_fitting(domain, tried[0], kept, tail, recent, lead or None)
            if action is None and len({m.entity for m in mentions}) > 1:
                # "bring a coffee to the manager" where nothing gives to a person: the thing is fetched
                # (`pick_up(coffee)`), not left out; a clause that names one thing ("put the buffer")
                # waits for the next one to complete it
                action = _bind_clause(domain, _same_object_actions(domain, tried[0], arity=1), mentions, "", [], "")
        if action is None and said is None and tried:
            pending = (tried, mentions)
        if action is not None and not domain.actions[action.name].extraneous and (not actions or actions[-1] != action):
            actions.append(action)
        if said is None and tokens and not (action is not None and any(p.is_text for p in domain.actions[action.name].params)):
            last_done = clause[tokens[start].start():].strip(" .,;!?").split()
        recent.extend(_named_with_owners(resolver, mentions))
    made_by.extend([len(spans) - 1] * (len(actions) - len(made_by)))
    # each clause's steps were read in the order of the words, so a pronoun finds what it stands for; they
    # happen in the clauses' own order ("return to the dock after putting the buffer away")
    rank = {clause: at for at, clause in enumerate(clause_order(command, spans))}
    actions = [a for _, a in sorted(zip(made_by, actions), key=lambda pair: rank[pair[0]])]
    return Candidate("keywords", tuple(actions), raw=command)


_POSSESSIVE = re.compile(r"\b([A-Za-z]+)'s\b")


def _named_with_owners(resolver, mentions: list[Mention]) -> list[str]:
    """The entities of `mentions`, each after whoever a possessive inside its words names ("Ben's
    office": ben, then office_b), so a later pronoun finds its owner ("go to Ben's office and ask him
    ..."), the place still the latest thing named."""
    out: list[str] = []
    for m in mentions:
        for owner in _POSSESSIVE.finditer(m.text):
            out += [o.entity for o in resolver.mentions(owner.group(1)) if o.entity != m.entity]
        out.append(m.entity)
    return out


def _past_going(post, going: frozenset[str], words: list[str], tokens, mentions: list[Mention], start: int,
                readings: list[tuple[int, list[str]]], split) -> tuple[int, list[tuple[int, list[str]]]]:
    """Where a verb of going comes right before another verb ("go fetch the tape", "come help me", "go
    knock on room 102"), the second verb and its readings: the going is the way to what it is done to,
    which the domain's way to places writes where its people do (`+arrive`). A verb of going is one of
    the actions `going` (those the domain reads "go" as). A word inside a mention is no verb ("go clean
    dishes" names the clean dishes); elsewhere `start` and `readings` as they are."""
    if not readings:
        return start, readings
    length, forms = readings[-1]  # the keyword as written, not one whose parts have words between
    after = start + length
    if not going or after >= len(words) or not going & {s.name for f in forms for s in post.candidates(f)} \
            or any(m.start <= tokens[after].start() < m.end for m in mentions):
        return start, readings
    then = post.readings_at(words, after, split)
    return (after, then) if then else (start, readings)


def _sources_last(clause: str, mentions: list[Mention]) -> list[Mention]:
    """The clause's mentions with those it names as where something comes from ("from room 101", "out
    of the freezer") last, so a step that leaves or gives a thing takes the place it goes to first: "take
    the sample from room 101 to the lab" leaves it at the lab. A source still fills a parameter nothing
    else fits ("bring the sample from the lab")."""
    return sorted(mentions, key=lambda m: comes_from(clause, m))


def _same_object_actions(domain: Domain, schemas: list[ActionSchema], arity: int | None = None) -> list[ActionSchema]:
    """The actions that take what a keyword's actions take first, with as many parameters (or `arity`)
    and no free text: what the verb may mean where the clause names something of another type for the
    rest (with `arity=1`, what the verb does to the thing alone: fetching it, by an action that takes
    at least what the verb's takes first: "hand the spoon to the chef" where only food is served to a
    person is `take(spoon)`, which takes food and utensils)."""
    kin: list[ActionSchema] = []
    for schema in schemas:
        kin += [other for other in domain.actions.values()
                if other not in schemas and other not in kin and not other.extraneous and schema.params
                and len(other.params) == (arity or len(schema.params)) and not any(p.is_text for p in other.params)
                and (other.params[0].types == schema.params[0].types
                     or (arity == 1 and set(schema.params[0].types) <= set(other.params[0].types)))]
    return kin


_SENT = frozenset({"to", "into", "onto"})  # "take them to the shipping area": where the thing is sent


def _sent_on(domain: Domain, action: Action, clause: str, mentions: list[Mention], tail: str,
             recent: list[str], lead: str | None) -> Action | None:
    """The same-object kin of a step that leaves out a place the clause sends its thing to ("take them
    to the shipping area", where `take` is `pick(item)`: `place(tape, shipping_area)`), where the kin
    takes the thing and every entity the clause names but where it comes from; else None. A place
    after "from" or "in" is where the thing is, and keeps the step ("pick up the box in aisle 1")."""
    sent = [m for m in mentions if m.entity not in action.args and preposition_before(clause, m) in _SENT]
    if not sent or not action.args:
        return None
    # where the thing comes from is no parameter of the step that sends it on ("take the package from
    # reception to Ben's office")
    kept = [m for m in mentions if not comes_from(clause, m)]
    kin = _bind_all(domain, _same_object_actions(domain, [domain.actions[action.name]], arity=len(action.args) + len(sent)),
                    kept, tail, recent, lead)
    return kin if kin is not None and kin.args[0] == action.args[0] else None


def _only_fitting(domain: Domain, schemas: list[ActionSchema], mentions: list[Mention], tail: str,
                  recent: list[str], lead: str | None) -> Action | None:
    """The one action other than `schemas`, with a parameter for what a pronoun object stands for
    (`lead`) and each entity the clause names and no free text, that takes them all; None where none or
    several do. Where the verb means carrying a thing and the pronoun is a person, the action for a
    person and a place is what it means ("bring her to the meeting room", "take him to the kitchen":
    `escort`), but only where nothing else could be; so is a verb the domain does not know, where the
    clause names two things or more ("bring towels to the housekeeper": `unload(towels, housekeeper)`)."""
    arity = len({*([lead] if lead else []), *(m.entity for m in mentions)})
    fitting = []
    for other in domain.actions.values():
        if other in schemas or other.extraneous or len(other.params) != arity \
                or any(p.is_text for p in other.params):
            continue
        action = _bind_all(domain, [other], mentions, tail, recent, lead)
        if action is not None and (lead is None or lead in action.args):
            fitting.append(action)
    return fitting[0] if len(fitting) == 1 else None


def _bind_all(domain: Domain, schemas: list[ActionSchema], mentions: list[Mention], tail: str, recent: list[str],
              lead: str | None) -> Action | None:
    """`_bind_clause` over `schemas`, kept only where the step uses every entity the clause names."""
    action = _bind_clause(domain, schemas, mentions, tail, recent, "", lead) if schemas else None
    named = {m.entity for m in mentions}
    return action if action is not None and named <= set(action.args) else None


def _report_in(reports: list[Report], start: int, end: int) -> Report | None:
    """The first report that begins inside the clause spanning [start, end) of the command."""
    return next((r for r in reports if start <= r.start < end), None)


def _report_after(reports: list[Report], command: str, end: int, mentions: list[Mention]) -> Report | None:
    """The report that a clause ending at `end` introduces though it begins in a later clause: one that
    only more addressees come before ("tell Anna | and Ben that lunch is ready" says it to Anna too)."""
    report = next((r for r in reports if r.start >= end), None)
    if report is None:
        return None
    between = command[end:report.start]
    for m in sorted((m for m in mentions if end <= m.start and m.end <= report.start), key=lambda m: m.start, reverse=True):
        between = between[:m.start - end] + " " + between[m.end - end:]
    words = _WORD.findall(between.lower())
    return report if words and set(words) <= _GAPPED_WORDS | {"and", "or", "that"} else None


# the words besides its entities of a clause whose verb is left out ("and the blue block on the yellow one")
_GAPPED_WORDS = frozenset({"the", "a", "an", "some", "my", "your", "our", "his", "her", "their", "this", "that",
                           "on", "onto", "in", "into", "to", "at", "from", "for", "with", "of", "off", "too", "please"})


def _entities_alone(clause: str, mentions: list[Mention]) -> bool:
    """Whether a clause says nothing but entities, articles and prepositions ("the sample rack in the
    freezer"; not "it's probably in the kitchen")."""
    rest = clause
    for m in sorted(mentions, key=lambda m: m.start, reverse=True):
        rest = rest[:m.start] + " " + rest[m.end:]
    return bool(mentions) and all(w.lower() in _GAPPED_WORDS for w in _WORD.findall(rest))


def _completed(domain: Domain, pending: tuple[list[list], list[Mention]] | None, mentions: list[Mention],
               clause: str) -> list[Action]:
    """The previous clause's verb, which found no entities to fill it, bound with its entities and this
    clause's, where this one is entities alone: "put the buffer and the sample rack in the freezer" cut
    at "and" is `put_in(buffer, freezer) put_in(sample_rack, freezer)`, the step done for each thing
    of the kind the first clause named, so the verifiers see the program that coordination would make
    of it. Where none of the verb's actions takes them, the action that takes the same first thing and
    all of them does, as in a clause of its own (`_same_object_actions`), else the one action that
    takes them all (`_only_fitting`). Empty where nothing fits."""
    if pending is None or not _entities_alone(clause, mentions):
        return []
    # an entity of the kind the first clause named is coordinated with it ("the chips and the soda to my
    # friend": the soda is given too, not given to)
    rest = [m for m in mentions if not any(domain.share_type(m.entity, p.entity) for p in pending[1])]
    action = next((bound for schemas in pending[0]
                   if (bound := _bind_clause(domain, schemas, [*pending[1], *rest], "", [], "")) is not None), None)
    if action is None and pending[0] and rest:
        # "bring the water and the snacks to the meeting room" where `bring` only gives to a person: the
        # action that takes the same thing and the place (`drop_off(water, meeting_room)`), as for one
        # thing; else the one action that takes them all ("take a coffee and a wine to the window table"
        # where "take ... to" seats a person: `serve`)
        named = [*pending[1], *rest]
        action = _bind_all(domain, _same_object_actions(domain, pending[0][0]), named, "", [], None) \
            or _only_fitting(domain, pending[0][0], named, "", [], None)
    if action is None:
        return []
    first = next((a for a in action.args if a in {p.entity for p in pending[1]}), None)
    if first is None:
        return [action]
    others = [m.entity for m in mentions if m not in rest and m.entity != first]
    copies = [Action(action.name, tuple(other if a == first else a for a in action.args)) for other in others]
    return [action, *(c for c in dict.fromkeys(copies) if domain.check(c) is None)]


def _gapped(domain: Domain, actions: list[Action], mentions: list[Mention], clause: str) -> Action | None:
    """A clause with no verb that names only what the previous clause's verb takes ("put the yellow
    block on the green block and the blue block on the yellow block"): the previous step's action with
    this clause's entities (its opposite where the clause ends in the opposite particle: "turn the radio
    off and the compressor on"), every entity parameter filled by them, or the step on the one thing of the
    previous step's kind where the rest are more than it takes ("... and the bowl in the sink"); None
    where they do not fill it or the clause says more than entities and prepositions ("it's probably in
    the kitchen")."""
    if not actions or not _entities_alone(clause, mentions):
        return None
    schema = domain.actions[actions[-1].name]
    if any(p.is_text for p in schema.params) or not schema.params:
        return None
    # "turn the radio off and the compressor on": the particle after the entities asks for the opposite
    tail = _WORD.findall(clause[max(m.end for m in mentions):].lower())
    turned = turned_by(domain, schema.name, tail[-1]) if tail else None
    if turned is not None:
        schema = domain.actions[turned]
    action = _bind_clause(domain, [schema], mentions, "", [], "")
    if action is not None and len({m.entity for m in mentions}) <= len(action.args):
        return action
    # "wash the knife and the bowl in the sink", "grab the eggs and the bread from the pantry": the one
    # thing of the kind the previous step acted on is coordinated with it, and the rest says where
    # both are; the same step on it alone
    done_on = _object_of(domain, actions)
    like = [m for m in mentions if done_on is not None and m.entity != done_on and domain.share_type(m.entity, done_on)]
    if len({m.entity for m in like}) != 1 or like[0].start > min(m.start for m in mentions):
        return None
    alone = _bind_clause(domain, [schema], like[:1], "", [], "")
    return alone if alone is not None and alone.args == tuple(
        like[0].entity if a == done_on else a for a in actions[-1].args) else None


def _object_pronoun(words: list[str], tokens, start: int, mentions: list[Mention]) -> bool:
    """Whether the verb's object is a pronoun: one comes after the verb and before any entity the
    clause names ("put it on the green cube", "bring it to me")."""
    first = min((m.start for m in mentions), default=None)
    return any(words[i] in PRONOUNS and (first is None or tokens[i].start() < first) for i in range(start + 1, len(words)))


def _object_of(domain: Domain, actions: list[Action]) -> str | None:
    """What the previous clause acted on: its step's first entity ("lift the red cube off the blue one
    and put it ...": the red cube), which a pronoun object stands for before the last entity named."""
    if not actions:
        return None
    return next((a for a in actions[-1].args if a in domain.entities), None)


def _bind_clause(domain: Domain, schemas, mentions: list[Mention], tail: str, recent: list[str],
                 speech: str, lead: str | None = None, refers: bool = False,
                 sources: frozenset[str] = frozenset()) -> Action | None:
    """The best-fitting schema for a clause: every required parameter filled, most of the clause's
    entities used, then one that uses the first of them, then the narrowest parameter types (as
    post-processing chooses). `lead`: what a pronoun object stands for, offered first (before the entities the clause names). A parameter the
    clause fills with nothing takes the latest fitting entity named before it where a pronoun follows
    the verb, or `refers` (a possessive inside the keyword: "take their order"), or a pronoun object
    inside the keyword stands for no `lead` the action can take ("switch it on" after "put the plates
    in the incubator": the plates are no machine, the incubator is), or the verb ends a clause that names
    nothing ("go to room 205, knock, and ...": the room it went to is knocked on). Of those, none of
    `sources` (what the command names only as where things come from) fills a parameter after the
    first: "grab the package from the mail room and put it on Ben's desk" leaves nothing in the mail
    room."""
    said_pronoun = refers or any(w in PRONOUNS for w in tail.split()) or (not mentions and not tail.strip() and lead is None)
    best: tuple[tuple, Action] | None = None
    for order, schema in enumerate(schemas):
        pronoun = said_pronoun or (lead is not None and not any(domain.fits(lead, p) for p in schema.params))
        pool = list(dict.fromkeys([*([lead] if lead else []), *(m.entity for m in mentions)]))
        values: list[str] = []
        specificity = 0
        ok = True
        for k, param in enumerate(schema.params):
            if param.is_text:
                text = speech
                if not text:
                    ok = param.optional
                    break
                values.append(text)
                continue
            pick = next((e for e in pool if domain.fits(e, param)), None)
            if pick is None and pronoun:
                pick = next((e for e in reversed(recent) if domain.fits(e, param) and not (k and e in sources)), None)
            if pick is None:
                ok = param.optional
                break
            if pick in pool:
                pool.remove(pick)
            values.append(pick)
            specificity += len(domain.candidates(param))
        if not ok:
            continue
        used = len(mentions) - sum(1 for e in pool if e != lead)
        # of as many, the one that acts on what the verb does first ("bring a cart to the customer at the
        # entrance" hands the cart; `guide(customer, entrance)` leaves it out)
        key = (used, bool(mentions) and mentions[0].entity in values, -specificity, -order)
        if best is None or key > best[0]:
            best = (key, Action(schema.name, tuple(values)))
    return best[1] if best else None


# words that join an addressee to what follows it ("the patient in room 102")
_LINKING = frozenset({"the", "a", "an", "my", "your", "our", "his", "her", "their", "in", "at", "from"})


def _after_addressee(tokens, mentions: list[Mention], at: int) -> int:
    """The first word from `at` on that is not part of whom the clause speaks to: "remind the patient in
    room 102 | to drink some water" says "drink some water", not the patient's room."""
    spans = [(m.start, m.end) for m in mentions]

    def inside(i: int) -> bool:
        return any(a <= tokens[i].start() < b for a, b in spans)

    while at < len(tokens) and (inside(at) or (tokens[at].group().lower() in _LINKING and at + 1 < len(tokens)
                                               and any(inside(j) for j in range(at + 1, min(at + 3, len(tokens)))))):
        at += 1
    return at


def _before_addressee(tokens, mentions: list[Mention]) -> int | None:
    """Where whom a clause speaks to begins when it ends the clause after "to" ("say good morning to
    the students": "good morning"), else None: an entity the resolver found, with its determiners, or
    an object pronoun, right at the clause's end."""
    words = [t.group().lower() for t in tokens]
    end = len(words)
    for _ in range(2):  # whom, and where they are ("to the guests in the living room")
        at = end
        if at and words[at - 1] in _ADDRESSED:
            at -= 1
        else:
            last = next((m for m in mentions if at and m.end >= tokens[at - 1].end() > m.start), None)
            if last is None:
                return None
            at = next((i for i, t in enumerate(tokens) if t.end() > last.start), at)
        while at > 0 and words[at - 1] in _LINKING - {"in", "at"}:
            at -= 1
        if at > 1 and words[at - 1] == "to":
            return at - 1
        if not (at > 1 and words[at - 1] in ("in", "at")):
            return None
        end = at - 1
    return None


_ADDRESSED = ADDRESSEES - {"you"}  # the command's "you" is the robot, not whom it speaks to


def _speech(tail: str) -> str:
    """What a say/ask clause says: its words after the verb, without a leading addressee or `that`."""
    words = tail.split()
    while words and words[0] in {"them", "him", "her", "me", "us", "everyone", "to", "that", "the", "my", "your"}:
        words = words[1:]
    return " ".join(words)
