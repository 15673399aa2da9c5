"""Verifiers: checks that score a candidate program against the command and the domain, and the choice.

Each verifier maps (command evidence, candidate) to a number in [0, 1], higher is better, and says
nothing about how it was produced, so a model's output, a retrieved neighbour and the keyword reading
compete on equal terms. The choice is the candidate with the highest weighted sum; of equal sums, the
one that does more of the command's verbs (where `verbs` is weighted), then the earlier generator (the
model first). Weights are a `PipelineConfig` setting, chosen on a development
split (docs/pipeline-settings.md).

- `entities`: the share of the entities the command names that the program uses (coverage); whom
  the command's reports are said to counts as used by a program that says something (`say(...)` for
  "tell the nurse that ...": the search for the nurse comes after the choice).
- `sources`: 0 when the program leaves or gives a thing at what the command names only as where it
  comes from ("pick up the sample from room 101 and drop it off at the lab": not
  `drop_off(sample, room_101)`), else 1.
- `focus`: the share of the program's entities that the command names, the program's own neighbour
  needs or the domain implies (`implied`: cas.pipeline.implied, when the pipeline asks for it); a
  retrieved program about another room scores low.
- `verbs`: the share of the command's action keywords ("turn off", "vacuum"; not those inside what it
  reports: "remind Alice to collect her package" asks for no `grasp`) whose action the program
  contains; an action whose keywords contradict the command's (`activate` for "turn off"), or that the
  command forbids ("don't open the door", "without locking it": a keyword after a negation), counts
  against.
- `executable`: the share of steps the domain's PDDL model can run (directly or after filling in
  implied steps); impossible steps count against. Neutral (1) for a domain without PDDL semantics.
- `speech`: 0 when a say/ask merely repeats the command, or says nothing but names and pronouns
  (`say("the chef")`), else 1.
- `asked`: 0 when the program speaks where the command asks for no speech: every clause of it has a
  keyword of an action that says nothing ("look for the nurse at the front desk": `find`), none of one
  that speaks, and it reports nothing; else 1. A clause with no keyword ("greet the guests", "ask the
  doctor to come") may ask for speech in words the domain's keywords lack, so it leaves speech free.
- `reports`: how fully the program says what the command reports (cas.pipeline.reported: "tell him
  the patient in room 101 is awake"): per report, the best word F1 of a speech step's text with it,
  averaged; 0 for a program that says nothing, 1 where nothing is reported. A small model shortens
  what it is told to say ("the patient is awake") or says one word of it.
- `order`: the share of the command's consecutive clauses whose steps come in the command's order
  ("go to the supply room and get a blanket": not `pick(blanket) navigate(supply_room)`). A clause's
  step is the program's first step of an action its keywords name, on an entity the clause names where
  it names one. The clauses are taken in the order their steps happen (`clause_order`: "before you
  vacuum, close the door" is close, then vacuum). Neutral (1) where fewer than two clauses have such a
  step, or where the command says "before" or "after" elsewhere than at a clause's start, "first",
  "once" or "until", which may tell the steps in another order than the words.
- `repeats`: the share of steps that are not repeats of an earlier identical step.
- `nonempty`: 1 for a program with at least one action.
- `consensus` (off by default): the candidate's mean agreement with the other candidates (F1 of their
  actions as multisets, free text equal). Minimum-Bayes-risk choice: when the candidates are several
  people's programs for similar commands (retrieved neighbours) and the model's edits of them, the one
  most like the rest is the best guess at what yet another person would write.
- `neighbours` (off by default): the candidate's mean agreement (the same F1) with the programs of the
  retrieved neighbours the edits were made from, their entities swapped for the command's as the
  `retrieval` generator swaps them. The neighbours vote without standing: people's programs for similar
  commands are evidence of what a person writes (how much, and how long) even where the one that is
  chosen must be the model's edit.
- `states` (off by default): the same vote in state space. Each candidate and each neighbour's program
  is simulated from the domain's initial state (cas.sim.state: implied steps filled in, impossible ones
  skipped), and the candidate scores the mean final-state similarity it would get with each neighbour's
  program as the reference: the measure the evaluation reports, so this is its minimum-Bayes-risk
  choice. Two programs that differ in steps but reach the same state agree here; one that stops short
  of what the neighbours do scores low. Neutral (1) without neighbours or PDDL semantics.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

from cas.actions import Action
from cas.domain.grammar import command_words
from cas.domain.model import Domain, erase_text
from cas.errors import CasError
from cas.pipeline.candidates import PARTICLE_GAP, Candidate, clause_order, clause_spans, entity_args
from cas.pipeline.pairs import opposite
from cas.pipeline.postprocess import negation_at, postprocessor_for
from cas.pipeline.resolve import blanked, resolver_for

VERIFIERS = ("entities", "focus", "verbs", "executable", "speech", "asked", "sources", "reports", "order",
             "repeats", "nonempty", "consensus", "neighbours", "states")
DEFAULT_WEIGHTS: dict[str, float] = {"entities": 1.0, "focus": 0.5, "verbs": 1.0, "executable": 0.5,
                                     "speech": 1.0, "asked": 1.0, "sources": 1.0, "reports": 1.0, "order": 0.5,
                                     "repeats": 0.5,
                                     "nonempty": 2.0}
_WORD = re.compile(r"[a-z']+")
# words that may tell the steps in another order than the command's words ("before you leave, ...")
_REORDERING = frozenset({"before", "after", "first", "once", "until"})


@dataclass(frozen=True)
class Evidence:
    """What the command says, computed once per command for every candidate."""

    command: str
    entities: tuple[str, ...]  # the entities the command names
    allowed: frozenset[str]  # entities a program may use without counting against `focus`
    verb_actions: frozenset[str]  # actions whose keywords occur in the command
    opposed: frozenset[str]  # actions the command's keywords rule out (the other action of the same device)
    voters: tuple[tuple[Action, ...], ...] = ()  # the retrieved neighbours' programs (`neighbours`)
    reports: tuple[tuple[str, ...], ...] = ()  # the words of what the command reports, lower case (`reports`)
    silent: bool = False  # every clause asks for an action that says nothing, none for speech (`asked`)
    sources: frozenset[str] = frozenset()  # what the command names only after "from" (`sources`)
    # per clause in order, (the actions its keywords name, the entities it names); empty where the
    # command's order of words need not be the order of steps (`order`)
    clause_steps: tuple[tuple[frozenset[str], frozenset[str]], ...] = ()
    forbidden: frozenset[str] = frozenset()  # actions of keywords after a negation ("don't open the door")
    addressed: frozenset[str] = frozenset()  # whom the command's reports are said to (`entities`)
    mentioned: tuple[str, ...] = ()  # the entities the command names, in the order it first names them (ties)
    # where the command is silent, the words of its names, articles, possessives and pronouns, which
    # speech that says it back may leave out (`speech`: `named_words`)
    named_words: frozenset[str] = frozenset()


def command_evidence(domain: Domain, command: str, entities: list[str], implied: Sequence[str] = (),
                     voters: Sequence[tuple[Action, ...]] = (), reports: Sequence[Sequence[str]] = (),
                     sources: Sequence[str] = (), every_reading: bool = False,
                     said: Sequence[tuple[int, int]] = (), addressed: Sequence[str] = ()) -> Evidence:
    """What the command says, for every candidate. `sources`: what it names only as where a thing
    comes from ("from the kitchen"). The command's verbs are read as the keyword reading reads them
    ("put ... on" before "put"); `every_reading`: every action any keyword at a word may be, for a
    question of coverage ("get the bags from my roommate" is covered by `grab` and by `receive`).
    `said`: the character spans of what the command reports, whose words are what is to be said, not
    what to do ("remind Alice to collect her package": no `grasp` asked for), as the keyword reading
    looks for its verb before them. `addressed`: whom those reports are said to, dealt with by a
    program that says something (the `entities` verifier)."""
    post = postprocessor_for(domain)
    unsaid = blanked(command, said)  # the command with what it reports blanked out: where its verbs are read
    hits: set[str] = set()
    forbidden: set[str] = set()
    silent = True  # until a clause has no keyword, or one of an action that speaks
    resolver = resolver_for(domain)
    lowered = unsaid.lower()
    spans = clause_spans(lowered)
    # a "before" or "after" that opens a clause is read by `clause_order`; any other word that may tell
    # the steps in another order than the words leaves `order` neutral
    told = [w for a, b in spans for w in _WORD.findall(lowered[a:b])[_opens_in_order(lowered[a:b]):]]
    ordered = not _REORDERING & set(told)
    clause_steps: list[tuple[frozenset[str], frozenset[str]]] = []
    in_order = clause_order(lowered, spans)
    for clause in (lowered[spans[k][0]:spans[k][1]] for k in in_order):
        clause_words = _WORD.findall(clause)
        split = post.split_keywords(clause_words, PARTICLE_GAP)
        here: set[str] = set()
        negated = negation_at(clause_words)
        for start in range(len(clause_words)):
            readings = post.readings_at(clause_words, start, split)  # as the keyword reading reads them
            forms = [f for _, fs in readings for f in fs] if every_reading else (readings[0][1] if readings else [])
            names = {s.name for form in forms for s in post.by_keyword[form]}
            # what the command forbids ("don't open the door") is asked for by no clause and counts against
            (forbidden if negated is not None and negated < start else here).update(names)
        hits |= here
        if here and ordered:
            clause_steps.append((frozenset(here), frozenset(m.entity for m in resolver.mentions(clause))))
        silent = silent and bool(here) and not any(_speaks(domain, name) for name in here)
    forbidden -= hits  # a keyword another clause asks for is forbidden by none
    opposed = set(forbidden)
    for name in hits:
        for other in domain.actions.values():
            if other.name not in hits and opposite(domain, name, other.name):
                opposed.add(other.name)
    kept_reports = tuple(tuple(w.lower() for w in r) for r in reports if r)
    silent = silent and bool(hits) and not kept_reports
    return Evidence(command, tuple(entities), frozenset(entities) | frozenset(implied), frozenset(hits), frozenset(opposed),
                    tuple(tuple(v) for v in voters), kept_reports, silent,
                    frozenset(sources), tuple(clause_steps), frozenset(forbidden), frozenset(addressed),
                    tuple(dict.fromkeys(m.entity for m in resolver.mentions(command))),
                    named_words(domain, command) if silent else frozenset())


def _opens_in_order(clause: str) -> int:
    """1 where a clause opens with "before" or "after" (`clause_order` reads it), else 0."""
    return int(_WORD.findall(clause)[:1] in (["before"], ["after"]))


def _speaks(domain: Domain, name: str) -> bool:
    """Whether an action says something: it takes free text."""
    return any(p.is_text for p in domain.actions[name].params)


def score_entities(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    if not ev.entities:
        return 1.0
    used = set(entity_args(domain, cand.actions))
    if ev.addressed and any(_speaks(domain, step.name) for step in cand.actions):
        used |= ev.addressed  # "tell the nurse that ...": saying it deals with the nurse
    return sum(1 for e in ev.entities if e in used) / len(ev.entities)


def score_sources(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    if not ev.sources:
        return 1.0
    for action in cand.actions:
        schema = domain.actions.get(action.name)
        entity_params = [p for p in schema.params if not p.is_text] if schema else []
        if len(entity_params) == 2 and len(action.args) == 2 and action.args[1] in ev.sources:
            return 0.0
    return 1.0


def score_focus(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    used = entity_args(domain, cand.actions)
    if not used:
        return 1.0
    return sum(1 for e in used if e in ev.allowed) / len(used)


def score_verbs(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    if not ev.verb_actions:
        return 1.0
    names = {a.name for a in cand.actions}
    covered = len(ev.verb_actions & names) / len(ev.verb_actions)
    against = sum(1 for a in cand.actions if a.name in ev.opposed) / max(1, len(cand.actions))
    return max(0.0, covered - against)


def score_executable(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    if not cand.actions:
        return 1.0
    from cas.sim.state import check_program

    try:
        steps = check_program(domain, list(cand.actions))
    except CasError:
        return 1.0
    return sum(1 for s in steps if s.status != "impossible") / len(steps)


def spoken(domain: Domain, actions: Sequence[Action]) -> list[str]:
    """The free-text arguments of a program's steps, in order: what it says."""
    return [arg for action in actions if action.name in domain.actions
            for param, arg in zip(domain.actions[action.name].params, action.args) if param.is_text]


REPEAT_SIMILARITY = 0.8  # the word Jaccard at which what is said repeats what was heard


def says_back(said: str, heard: str, droppable: frozenset[str] = frozenset()) -> bool:
    """Whether `said` has nearly the words of `heard` (word-set Jaccard at least `REPEAT_SIMILARITY`):
    speech that repeats the command, or a part of it (cas.pipeline.echoes), instead of doing it. Words
    of `heard` in `droppable` that `said` leaves out do not count."""
    a, b = set(_WORD.findall(said.lower())), set(_WORD.findall(heard.lower()))
    b -= droppable - a
    return bool(a) and bool(b) and len(a & b) / len(a | b) >= REPEAT_SIMILARITY


# the words besides names in speech that says nothing ("the eggs and bread", "it", "to the chef")
_EMPTY_SPEECH_WORDS = frozenset({"the", "a", "an", "some", "my", "your", "his", "her", "their", "our", "and", "or",
                                 "to", "it", "them", "him", "this", "that"})


def names_only(domain: Domain, said: str) -> bool:
    """Whether `said` is nothing but the names of entities or of their types, pronouns and articles
    (`say("the chef")`, `report("it")`, `say("the eggs and bread")`, `say("a story.")`): a small
    model's way of filling the text of a step it should not have taken, never what a person has the
    robot say."""
    rest = blanked(said.lower(), [(m.start, m.end) for m in resolver_for(domain).mentions(said.lower())])
    words = _WORD.findall(rest)
    return bool(_WORD.findall(said)) and all(w in _EMPTY_SPEECH_WORDS or w.rstrip("s") in domain.types for w in words)


def _of_a_report(ev: Evidence, said: str) -> bool:
    """Whether every word of `said` is a word of one thing the command reports: a piece of it ("tell my
    roommate to go to the kitchen" as `say("to the kitchen.")`), which the reported speech makes whole
    (cas.pipeline.reported), not names said for nothing."""
    words = set(_WORD.findall(said.lower()))
    return bool(words) and any(words <= set(report) for report in ev.reports)


def score_speech(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    return 0.0 if any(says_back(text, ev.command, ev.named_words) or (names_only(domain, text) and not _of_a_report(ev, text))
                      for text in spoken(domain, cand.actions)) else 1.0


def named_words(domain: Domain, command: str) -> frozenset[str]:
    """The words of the command's mentions of entities, and its articles, possessives and pronouns: what speech
    that says back a command asking for no speech leaves out when it drops whom or what the command
    names ("Get my roommate a glass of water" as `say("Get a glass of water.")`)."""
    lowered = command.lower()
    words = {w for m in resolver_for(domain).mentions(lowered) for w in _WORD.findall(lowered[m.start:m.end])}
    return frozenset(words | (_EMPTY_SPEECH_WORDS & set(_WORD.findall(lowered)) - {"and", "or", "to"}))


def score_asked(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    return 0.0 if ev.silent and spoken(domain, cand.actions) else 1.0


def score_reports(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    if not ev.reports:
        return 1.0
    said = [Counter(command_words(text.lower())) for text in spoken(domain, cand.actions)]
    return sum(max((_f1(Counter(report), words) for words in said), default=0.0) for report in ev.reports) / len(ev.reports)


def score_order(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    at = []
    for verbs, named in ev.clause_steps:
        found = next((i for i, a in enumerate(cand.actions)
                      if a.name in verbs and (not named or named & set(a.args))), None)
        if found is not None:
            at.append(found)
    pairs = list(zip(at, at[1:]))
    return sum(1 for a, b in pairs if a <= b) / len(pairs) if pairs else 1.0


def score_repeats(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    if not cand.actions:
        return 1.0
    return len(set(cand.actions)) / len(cand.actions)


def score_nonempty(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    return 1.0 if cand.actions else 0.0


def score_neighbours(domain: Domain, ev: Evidence, cand: Candidate) -> float:
    if not ev.voters:
        return 1.0
    bag = _bag(domain, cand.actions)
    return sum(_f1(bag, _bag(domain, v)) for v in ev.voters) / len(ev.voters)


# consensus and states are computed over all candidates at once, in choose()
SCORERS = {"entities": score_entities, "focus": score_focus, "verbs": score_verbs, "executable": score_executable,
           "speech": score_speech, "asked": score_asked, "sources": score_sources, "reports": score_reports,
           "order": score_order, "repeats": score_repeats, "nonempty": score_nonempty, "neighbours": score_neighbours}


def score(domain: Domain, ev: Evidence, cand: Candidate, weights: dict[str, float]) -> dict[str, float]:
    """Every weighted verifier's score of a candidate, and their weighted sum under `total`."""
    out = {name: round(SCORERS[name](domain, ev, cand), 4) for name, w in weights.items() if w}
    out["total"] = round(sum(weights[name] * value for name, value in out.items()), 4)
    return out


def _bag(domain: Domain, actions: tuple[Action, ...]) -> Counter:
    """Actions as a multiset, free text erased as the measures erase it (`erase_text`)."""
    return Counter(erase_text(domain, a) for a in actions)


def _f1(bag: Counter, other: Counter) -> float:
    """Multiset F1 of two programs' actions (1.0 for two empty ones)."""
    total = sum(bag.values()) + sum(other.values())
    return 2 * sum((bag & other).values()) / total if total else 1.0


def consensus(domain: Domain, candidates: list[Candidate]) -> list[float]:
    """Each candidate's mean multiset F1 with the others (1.0 when it is alone)."""
    bags = [_bag(domain, c.actions) for c in candidates]
    out = []
    for i, bag in enumerate(bags):
        sims = [_f1(bag, other) for j, other in enumerate(bags) if i != j]
        out.append(sum(sims) / len(sims) if sims else 1.0)
    return out


def state_agreement(domain: Domain, candidates: list[Candidate], voters: Sequence[tuple[Action, ...]]) -> list[float]:
    """Each candidate's mean final-state similarity with each voter's program as the reference (1.0 for
    all when there are no voters, the domain has no PDDL semantics, or no voter changes the state).

    Every program is simulated once, together (`simulate_together`), so the states compare."""
    from cas.sim.measure import measured, simulate_together, state_similarity

    if not voters or not candidates:
        return [1.0] * len(candidates)
    try:
        runs = simulate_together(domain, [c.actions for c in candidates] + list(voters))
    except CasError:  # no PDDL semantics: no state to compare
        return [1.0] * len(candidates)
    initial = measured(domain, runs[0].initial)
    finals = [measured(domain, r.final) for r in runs]
    references = finals[len(candidates):]
    out = []
    for final in finals[:len(candidates)]:
        sims = [x for x in (state_similarity(initial, ref, final) for ref in references) if x is not None]
        out.append(sum(sims) / len(sims) if sims else 1.0)
    return out


def settled(domain: Domain, weights: dict[str, float], produced: list[Candidate], total: int,
            agreement: bool = False) -> bool:
    """Whether the choice among `total` candidates is already known from the first ones `produced`, so
    the rest need not be generated. Exact, for a choice by consensus alone: when all but one of the
    candidates have the same actions (as a multiset), the first of them wins whatever the last one is
    (its agreement with each of them is the same s <= 1, so theirs is (k - 1 + s) / k >= its k·s / k),
    and ties go to the earliest. With any other verifier weighted nothing is settled early, unless
    `agreement`: then all but one agreeing settles it too, which is no longer exact (the last one could
    outscore them on the other verifiers) and is a setting measured on its own (`PipelineConfig.settle`)."""
    if not weights.get("consensus"):
        return False
    if not agreement and any(w for name, w in weights.items() if name != "consensus"):
        return False
    if not produced or len(produced) < total - 1:
        return False
    first = _bag(domain, produced[0].actions)
    return all(_bag(domain, c.actions) == first for c in produced[1:])


# verifiers that score a candidate against the others (or against the voters' simulated states)
_COLLECTIVE = {"consensus": lambda domain, ev, cands: consensus(domain, cands),
               "states": lambda domain, ev, cands: state_agreement(domain, cands, ev.voters)}


def choose(domain: Domain, ev: Evidence, candidates: list[Candidate], weights: dict[str, float]) -> tuple[int, list[Candidate]]:
    """(index of the chosen candidate, the candidates with their scores). Of equal totals, the one that
    does more of the verbs the command says wins ("wait at the nurses station": `wait()`, to which the
    way there is added, over `navigate(nurses_station)`), where `verbs` is weighted; then the keyword
    reading, made from the command's own words ("put the yellow block on the green block and the blue
    block on the yellow one" as two `stack`s, over a model's program that the verifiers score the same),
    unless an earlier candidate is the same program; then the earliest. Before the keyword reading, a
    candidate loses to another with the same steps in a better order: one whose steps follow the
    command's clauses (the `order` verifier's measure, weighted or not), then one that first deals with
    the entities in the order the command names them ("vacuum the bedroom and the master bedroom"). Only
    the same steps are compared so: a candidate that leaves an entity out is no better ordered for it."""
    plain = {k: v for k, v in weights.items() if k not in _COLLECTIVE}
    scores = [score(domain, ev, c, plain) for c in candidates]
    for name, collective in _COLLECTIVE.items():
        if weights.get(name):
            for s, agreement in zip(scores, collective(domain, ev, candidates)):
                s[name] = round(agreement, 4)
                s["total"] = round(s["total"] + weights[name] * agreement, 4)
    scored = [Candidate(c.source, c.actions, c.removed, c.raw, s) for c, s in zip(candidates, scores)]

    def own_words(i: int) -> bool:  # the keyword reading, where no earlier candidate is the same program
        return scored[i].source == "keywords" and all(c.actions != scored[i].actions for c in scored[:i])

    in_order = [(score_order(domain, ev, c), _in_mention_order(domain, ev.mentioned, c)) for c in candidates]
    bags = [Counter(c.actions) for c in candidates]

    def reordered_better(i: int) -> bool:  # another candidate of the same total has the same steps in a better order
        return any(bags[j] == bags[i] and in_order[j] > in_order[i]
                   and scored[j].scores["total"] == scored[i].scores["total"] for j in range(len(candidates)))

    best = max(range(len(scored)), key=lambda i: (scored[i].scores["total"], scored[i].scores.get("verbs", 0.0),
                                                  not reordered_better(i), own_words(i), -i))
    return best, scored


def _in_mention_order(domain: Domain, mentioned: Sequence[str], cand: Candidate) -> float:
    """The share of the candidate's entities, taken in the order its steps first use them, that come in
    the order the command names them (1.0 where fewer than two are named): a tie-break only."""
    rank = {name: k for k, name in enumerate(mentioned)}
    used = [rank[a] for a in dict.fromkeys(entity_args(domain, cand.actions)) if a in rank]
    pairs = list(zip(used, used[1:]))
    return sum(1 for a, b in pairs if a < b) / len(pairs) if pairs else 1.0


def parse_weights(text: str) -> dict[str, float]:
    """`entities=1,verbs=2` -> weights (unnamed verifiers 0); used by the `+verifiers=` spec option."""
    from cas.errors import BadInputError

    weights = {name: 0.0 for name in VERIFIERS}
    for part in filter(None, (p.strip() for p in text.split(","))):
        name, _, value = part.partition("=")
        if name not in VERIFIERS:
            raise BadInputError(f"unknown verifier '{name}': use {', '.join(VERIFIERS)}")
        try:
            weights[name] = float(value) if value else 1.0
        except ValueError:
            raise BadInputError(f"verifier weight '{value}' for '{name}' is not a number") from None
    return weights
