"""The three steps composed: command -> entities -> raw sequence -> grounded action sequence.

`Pipeline` holds a domain, a model and the settings; `translate` returns a `PipelineResult` that records
everything needed to trust the output: the resolved entities, the raw text of both model calls, every
removed action with its reason, and per-stage timings.
"""

from __future__ import annotations

import time
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass, field

from cas.actions import Action, Removal, format_sequence
from cas.domain.model import Domain, Example
from cas.domain.statics import static_requirements
from cas.errors import BadInputError, checked_option
from cas.llm.base import LLM, load_seconds
from cas.pipeline.accents import accented_words, plain, restore, restore_program
from cas.pipeline.arrival import arrivals_of, arrived, arrives_by_default, as_arrive, command_locations, places
from cas.pipeline.candidates import GENERATORS, Candidate, entity_args, keyword_candidate, retrieval_candidates
from cas.pipeline.clauses import Mended, mended
from cas.pipeline.completion import completed
from cas.pipeline.coordination import across_parts, expand_coordination, one_at_a_time, uncrossed
from cas.pipeline.entities import EntityInference, EntitySource, as_source, infer_entities
from cas.pipeline.examples import as_similarity, select_examples
from cas.pipeline.fetching import around_the_taking, as_fetch, left_on_the_way, taken_again, taken_up_at_the_end, with_fetches
from cas.pipeline.implied import implied_entities
from cas.pipeline.listener import spoken
from cas.pipeline.opposites import forbidden_steps, turned_round, undone_at_once
from cas.pipeline.ordering import as_order, runnable_order
from cas.pipeline.parse import parse_output
from cas.pipeline.parts import asked_by_any, command_parts
from cas.pipeline.phrases import interjected, phrased, renamed, said_nothing, without_addressee
from cas.pipeline.postprocess import ground, started_over, without_loops, without_repeats
from cas.pipeline.recipients import given
from cas.pipeline.references import other_instances
from cas.pipeline.reported import report_words, speech_words
from cas.pipeline.resolve import resolver_for
from cas.pipeline.roles import put_away, put_in_their_roles
from cas.pipeline.search import looked_for
from cas.pipeline.templates import template_program
from cas.pipeline.transfer import map_program
from cas.pipeline.translate import Mode, as_mode, generate
from cas.pipeline.unknown import unknown_words
from cas.pipeline.verifiers import DEFAULT_WEIGHTS, VERIFIERS, choose, command_evidence, settled
from cas.pipeline.wording import only_after, only_where_things_are
from cas.sim.repair import made_runnable, writes_every_step
from cas.sim.state import faults

MAX_COMMAND_CHARS = 500

# Where entities the command does not name may come from, for the grammar and the verifiers:
# `neighbours`, the entities of the retrieved programs an edit-mode call shows; `domain`, what the domain's
# PDDL links to the named entities (cas.pipeline.implied: the soda's fridge and kitchen). The default is
# this one tuple: add "domain" to turn the domain's on for every pipeline that does not set it.
IMPLIED_SOURCES = ("neighbours", "domain")
DEFAULT_IMPLIED: tuple[str, ...] = ("neighbours",)


def as_implied(value: str) -> tuple[str, ...]:
    """`+implied=neighbours,domain` (or `none`) -> the implied-entity sources, or BadInputError."""
    sources = tuple(dict.fromkeys(s.strip() for s in value.split(",") if s.strip() and s.strip() != "none"))
    unknown = [s for s in sources if s not in IMPLIED_SOURCES]
    if unknown:
        raise BadInputError(f"unknown implied-entity source(s) {', '.join(unknown)}: use {', '.join(IMPLIED_SOURCES)} "
                            "(comma-separated) or none")
    return sources


RUNNABLE = ("auto", "on", "fill", "off")  # fill: runnable step by step, detours kept


def as_runnable(value: str) -> str:
    """`+runnable=auto|on|fill|off` checked (one message for the library and the CLI)."""
    return checked_option("runnable", value, RUNNABLE)


@dataclass(frozen=True)
class PipelineConfig:
    mode: Mode = "pretrained"  # "finetuned": no action list in the prompt (a model trained on programs)
    constrained: bool = True  # grammar-constrained decoding from the domain (measured better: docs/pipeline-settings.md)
    shots: int = 1  # worked examples in the pretrained prompt: the nearest to the command (measured: docs/pipeline-settings.md)
    similarity: str = "stems"  # how worked examples are retrieved: stems | words (cas.pipeline.examples)
    max_steps: int | None = None  # the most steps a plan may have; None: the domain's `max_steps` (8 unless it says)
    strict_entities: bool = True  # grammar: leave out actions the relevant entities cannot fill
    speech_from_command: bool = True  # grammar: what say/ask say is made of the command's words
    statics: bool = True  # grammar: no argument the PDDL's static preconditions rule out, e.g. open(bathroom) (cas.domain.statics)
    entities: EntitySource = "auto"  # where entities come from: auto | model | command | both (see entities.py); edit mode reads auto as command
    references: bool = True  # "both guests", "the second guest", the named room's "lamp" read as the entities meant (cas.pipeline.references)
    # A run of steps that comes again right after itself said once (a small model in a loop; people
    # almost never write one: cas.pipeline.postprocess.without_loops; measured: docs/pipeline-settings.md).
    loops: bool = True
    # A chosen program's tail that starts it over, cut (a small model that has done the command begins
    # again: cas.pipeline.postprocess.started_over; measured: docs/pipeline-settings.md).
    restarts: bool = True
    coordination: bool = True  # "the lamp and the desk": what the program does to one it does to the other too (cas.pipeline.coordination)
    reported: bool = True  # "tell them they have a phone call": no entity of what is to be said, which makes the speech (cas.pipeline.reported)
    # Candidates and their choice (cas.pipeline.candidates, cas.pipeline.verifiers). With one generator
    # and one model candidate the model's answer is taken as it is, as in the paper.
    generators: tuple[str, ...] = ("model",)
    model_candidates: int = 1  # edit mode: one model call per retrieved neighbour, nearest first
    retrieval_candidates: int = 1  # with the "retrieval" generator: the nearest k examples' programs
    implied: tuple[str, ...] = DEFAULT_IMPLIED  # entities not named but available: IMPLIED_SOURCES, above
    verifier_weights: tuple[tuple[str, float], ...] = tuple(DEFAULT_WEIGHTS.items())
    # With the consensus and other verifiers weighted: stop when all edits but the last agree, as the
    # consensus alone does exactly (an approximation here, measured: docs/pipeline-settings.md).
    settle: bool = False
    # How many retrieved neighbours vote (`neighbours`, `states` verifiers); 0: as many as the edits,
    # the neighbours they were made from. More voters than edits costs no model call.
    voters: int = 0
    # Add the steps a majority of the voters share and the chosen program lacks, where they reach a fact
    # most of the voters reach (cas.pipeline.completion; measured: docs/pipeline-settings.md).
    completion: bool = False
    # Translate on its own each clause the program leaves out ("... and open the door") and put its
    # steps in, and put the clauses' steps in the order they happen ("before you vacuum, close the
    # door"; cas.pipeline.coverage; measured: docs/pipeline-settings.md).
    clauses: bool = False
    # Turn a step round where the command plainly asks for its opposite ("turn off" -> `deactivate`
    # where the program activates), and take out a step it forbids ("don't open the door";
    # cas.pipeline.opposites; measured: docs/pipeline-settings.md).
    opposites: bool = False
    # Make every step runnable where it stands and take detours out (cas.sim.repair): on, fill (detours
    # kept), off, or auto, which is on where the domain's people write every step (its `plan_style` is
    # every_step, or its worked examples run with nothing filled in; measured: docs/pipeline-settings.md).
    runnable: str = "auto"
    # Two entities the command puts the other way round ("the green block on the white block" for
    # `stack(white_block, green_block)`) exchanged, where the domain names the parameter after its
    # preposition (`onto`; cas.pipeline.roles), and a thing put away or back left where the domain keeps
    # it. Changes nothing in a domain without such names or locations.
    roles: bool = True
    # The step that gives a fetched thing to whom the command fetches it for ("fetch the notebook for
    # the student": `hand_over(notebook, student)`; cas.pipeline.recipients; measured:
    # docs/pipeline-settings.md).
    recipients: bool = True
    # The way to each place put in where the program leaves it out (cas.pipeline.arrival): on, off, or
    # auto, which is on in a domain with a navigation action and either no PDDL model or one whose
    # people write every step (measured: docs/pipeline-settings.md).
    arrive: str = "auto"
    # The fetch step put before a step the worked examples only do to a thing after taking it, where
    # nothing took it ("give the order sheet to the packer": `pick(order_sheet)` first;
    # cas.pipeline.fetching): on, off, or auto, which is on where the way to places is off (that way
    # fetches things where they are found).
    fetch: str = "auto"
    # The program's own steps moved earlier where the domain's PDDL model then runs them better ("take
    # the leftovers out of the fridge": the fridge opened before the grab; cas.pipeline.ordering): on,
    # off, or auto, which is on where the domain has PDDL and its people write key steps (measured:
    # docs/pipeline-settings.md); with `clauses`, also the parts' steps in the order of their words.
    order: str = "auto"
    # The paper's transfer route (cas.pipeline.transfer): translate in this other domain (the one a model
    # was fine-tuned on, with its example pool) and map the program in through keyword post-processing.
    via: str | None = None

    def __post_init__(self):
        as_mode(self.mode)  # a library caller's typo fails here, with the CLI's message
        as_source(self.entities)
        as_similarity(self.similarity)
        as_runnable(self.runnable)
        as_arrive(self.arrive)
        as_fetch(self.fetch)
        as_order(self.order)
        if self.shots < 0 or (self.max_steps is not None and self.max_steps < 1):
            raise BadInputError("shots must be >= 0 and max_steps >= 1")
        unknown = [g for g in self.generators if g not in GENERATORS]
        if unknown or not self.generators:
            raise BadInputError(f"unknown candidate generator(s) {', '.join(unknown) or '(none)'}: use {', '.join(GENERATORS)}")
        if self.model_candidates < 1 or self.retrieval_candidates < 1:
            raise BadInputError("model_candidates and retrieval_candidates must be >= 1")
        if self.voters < 0:
            raise BadInputError("voters must be >= 0 (0: as many as the edits)")
        as_implied(",".join(self.implied))
        bad = [name for name, _ in self.verifier_weights if name not in VERIFIERS]
        if bad:
            raise BadInputError(f"unknown verifier(s) {', '.join(bad)}: use {', '.join(VERIFIERS)}")

    @property
    def selects(self) -> bool:
        """Whether the verifiers choose (more than one candidate is produced)."""
        return len(self.generators) > 1 or (self.mode == "edit" and self.model_candidates > 1)


def config_from_options(options: dict[str, str], base: PipelineConfig | None = None) -> PipelineConfig:
    """A model spec's pipeline options (`+mode=edit+generators=model,retrieval+candidates=2`) applied to
    `base`, so one evaluation run can compare settings side by side. Unknown keys are left to others."""
    from dataclasses import replace

    from cas.pipeline.verifiers import parse_weights

    base = base or PipelineConfig()
    changes: dict = {}
    try:
        if "mode" in options:
            changes["mode"] = as_mode(options["mode"])
        if "shots" in options:
            changes["shots"] = int(options["shots"])
        if "steps" in options:
            changes["max_steps"] = int(options["steps"])
        if "similarity" in options:
            changes["similarity"] = options["similarity"]
        if "via" in options:
            changes["via"] = options["via"]
        if "generators" in options:
            changes["generators"] = tuple(g for g in options["generators"].split(",") if g)
        if "candidates" in options:
            changes["model_candidates"] = int(options["candidates"])
        if "retrieved" in options:
            changes["retrieval_candidates"] = int(options["retrieved"])
        if "entities" in options:
            changes["entities"] = as_source(options["entities"])
        if "implied" in options:
            changes["implied"] = as_implied(options["implied"])
        if "references" in options:
            changes["references"] = _switch(options["references"], "references")
        if "coordination" in options:
            changes["coordination"] = _switch(options["coordination"], "coordination")
        if "loops" in options:
            changes["loops"] = _switch(options["loops"], "loops")
        if "restarts" in options:
            changes["restarts"] = _switch(options["restarts"], "restarts")
        if "reported" in options:
            changes["reported"] = _switch(options["reported"], "reported")
        if "grammar" in options:
            changes["constrained"] = _switch(options["grammar"], "grammar")
        if "statics" in options:
            changes["statics"] = _switch(options["statics"], "statics")
        if "settle" in options:
            changes["settle"] = _switch(options["settle"], "settle")
        if "voters" in options:
            changes["voters"] = int(options["voters"])
        if "complete" in options:
            changes["completion"] = _switch(options["complete"], "complete")
        if "clauses" in options:
            changes["clauses"] = _switch(options["clauses"], "clauses")
        if "opposites" in options:
            changes["opposites"] = _switch(options["opposites"], "opposites")
        if "runnable" in options:
            changes["runnable"] = as_runnable(options["runnable"])
        if "roles" in options:
            changes["roles"] = _switch(options["roles"], "roles")
        if "recipients" in options:
            changes["recipients"] = _switch(options["recipients"], "recipients")
        if "arrive" in options:
            changes["arrive"] = as_arrive(options["arrive"])
        if "fetch" in options:
            changes["fetch"] = as_fetch(options["fetch"])
        if "order" in options:
            changes["order"] = as_order(options["order"])
        if "verifiers" in options:
            changes["verifier_weights"] = tuple(parse_weights(options["verifiers"]).items())
    except ValueError as exc:
        raise BadInputError(f"bad pipeline option in {options}: {exc}") from exc
    return replace(base, **changes)


def _switch(value: str, name: str) -> bool:
    """`on`/`off` (and yes/no, true/false, 1/0) of a spec option, or BadInputError."""
    if value in ("on", "yes", "true", "1"):
        return True
    if value in ("off", "no", "false", "0"):
        return False
    raise BadInputError(f"+{name}={value}: use on or off")


# What `default` adds in a domain whose file names no `default_model` (a robot of the user's own): the
# repairs that read only the command and the domain, and the command's own keyword reading as a second
# candidate beside the model's, for the verifiers to choose between (a bare model in a new domain often
# drops the verb the command names). Chosen on three development sets with the base model: the home
# commands, the tabletop and the restaurant (docs/pipeline-settings.md, "A domain of your own").
GENERIC_DEFAULT_OPTIONS = "+clauses=on+opposites=on+generators=model,keywords,template"


def resolve_default(spec: str, domain: Domain) -> str:
    """`default[+OPTIONS]` -> the domain's `default_model` (OPTIONS appended) when it names one, so a
    domain can ship the adapter and pool that did best on it; in a domain that names none, `default`
    with `GENERIC_DEFAULT_OPTIONS` before OPTIONS (which win), the model itself still `CAS_DEFAULT_MODEL`'s
    (cas.llm.registry); any other spec stays as it is."""
    base, plus, options = spec.partition("+")
    if base != "default":
        return spec
    if not domain.default_model:
        return f"default{GENERIC_DEFAULT_OPTIONS}{plus}{options}"
    return f"{domain.default_model}{plus}{options}"  # `default+` keeps its '+', so the bad option is reported


@dataclass
class PipelineResult:
    command: str
    domain: str
    model: str
    entities: list[str]
    actions: list[Action]
    removed: list[Removal]
    raw: dict[str, str]
    unresolved_entities: list[str] = field(default_factory=list)
    entity_sources: dict[str, str] = field(default_factory=dict)  # entity -> "command" | "model" | "implied"
    implied_entities: dict[str, str] = field(default_factory=dict)  # implied entity -> why (the domain's fact)
    provenance: list[list[str]] = field(default_factory=list)  # per action: command words it came from
    timings: dict[str, float] = field(default_factory=dict)
    cached: bool = False
    candidates: list[dict] = field(default_factory=list)  # every candidate with its verifier scores
    chosen: str = "model"  # the source of the returned program
    coordinated: list[Action] = field(default_factory=list)  # steps added for coordinated entities (cas.pipeline.coordination)
    completed: list[Action] = field(default_factory=list)  # steps added from the neighbours (cas.pipeline.completion)
    clauses_added: list[Action] = field(default_factory=list)  # steps of clauses the program left out (cas.pipeline.coverage)
    reordered: list[Action] = field(default_factory=list)  # steps moved to the order the clauses happen (cas.pipeline.coverage)
    # steps turned round to the opposite the command asks for (cas.pipeline.opposites), or into the one
    # action a part asks for where the program guessed another, or bound to what that part names
    # (cas.pipeline.coverage: asked_instead, rebound)
    turned: list[Action] = field(default_factory=list)
    # steps with two entities exchanged into their roles, or a thing put away where it is kept (cas.pipeline.roles)
    swapped: list[Action] = field(default_factory=list)
    runnable: list[dict] = field(default_factory=list)  # steps replaced to run where they stand (cas.sim.repair)
    given: list[Action] = field(default_factory=list)  # steps giving a thing to whom it is for (cas.pipeline.recipients)
    arrived: list[Action] = field(default_factory=list)  # the way to a place, put in (cas.pipeline.arrival)
    fetched: list[Action] = field(default_factory=list)  # the taking before a step that needs it (cas.pipeline.fetching)
    reported_speech: list[str] = field(default_factory=list)  # what the command says to say (cas.pipeline.reported)
    reported_entities: list[str] = field(default_factory=list)  # entities named only there, so not acted on
    unknown_words: list[str] = field(default_factory=list)  # things the command names that no entity is (cas.pipeline.unknown)

    def to_dict(self) -> dict:
        return {
            "command": self.command,
            "domain": self.domain,
            "model": self.model,
            "entities": self.entities,
            "entity_sources": self.entity_sources,
            "implied_entities": self.implied_entities,
            "unresolved_entities": self.unresolved_entities,
            "actions": [a.to_dict() for a in self.actions],
            "provenance": self.provenance,
            "raw": self.raw,
            "removed": [r.to_dict() for r in self.removed],
            "timings": self.timings,
            "cached": self.cached,
            "chosen": self.chosen,
            "candidates": self.candidates,
            "coordinated": [a.to_dict() for a in self.coordinated],
            "completed": [a.to_dict() for a in self.completed],
            "clauses_added": [a.to_dict() for a in self.clauses_added],
            "reordered": [a.to_dict() for a in self.reordered],
            "turned": [a.to_dict() for a in self.turned],
            "swapped": [a.to_dict() for a in self.swapped],
            "runnable": self.runnable,
            "given": [a.to_dict() for a in self.given],
            "arrived": [a.to_dict() for a in self.arrived],
            "fetched": [a.to_dict() for a in self.fetched],
            "reported_speech": self.reported_speech,
            "reported_entities": self.reported_entities,
            "unknown_words": self.unknown_words,
        }


def provenance_of(mentions, actions: Sequence[Action]) -> list[list[str]]:
    """Per action, the command's words its entity arguments came from (an entity's first mention)."""
    words: dict[str, str] = {}
    for mention in mentions:
        words.setdefault(mention.entity, mention.text)
    return [[words[a] for a in action.args if a in words] for action in actions]


def clean_command(command: str, limit: int = MAX_COMMAND_CHARS) -> str:
    """Normalise a command (unicode NFC, whitespace and control characters to single spaces) and check it."""
    if command is None:
        raise BadInputError("the command is empty")
    text = unicodedata.normalize("NFC", str(command))
    text = "".join(ch if unicodedata.category(ch)[0] != "C" else " " for ch in text)
    text = " ".join(text.split())
    if not text:
        raise BadInputError("the command is empty")
    if len(text) > limit:
        raise BadInputError(f"the command is {len(text)} characters long; the limit is {limit}")
    return text


class Pipeline:
    def __init__(self, domain: Domain, llm: LLM, config: PipelineConfig | None = None,
                 entity_llm: LLM | None = None, examples: Sequence[Example] | None = None):
        """`examples`: a pool of worked examples to retrieve from instead of the domain's own (for
        instance a dataset's training split, `cas translate --examples virtualhome:train`)."""
        self.domain = domain
        self.examples = examples
        self.llm = llm
        self.entity_llm = entity_llm or llm
        self.config = config or PipelineConfig()
        self._via: Pipeline | None = None  # the source domain's pipeline of the transfer route, built once
        self._clause: Pipeline | None = None  # this pipeline without `clauses`, for the clauses it leaves out

    def translate(self, command: str) -> PipelineResult:
        command = clean_command(command)
        read = plain(command)  # "café" read as "cafe", the entity's name (cas.pipeline.accents)
        result = self._translate(read)
        if read == command:
            return result
        words = accented_words(command)
        from dataclasses import replace
        return replace(result, command=command, actions=restore_program(self.domain, result.actions, words),
                       reported_speech=[restore(text, words) for text in result.reported_speech])

    def _translate(self, command: str) -> PipelineResult:
        cfg = self.config
        if cfg.via and cfg.via != self.domain.name:
            return self._translate_via(command)
        if cfg.constrained and cfg.statics:
            static_requirements(self.domain)  # the domain's PDDL, parsed once: set-up like a model's load, before the clock
        loads = [load_seconds()]  # a model's first call loads it: that time is reported as `load`, apart
        t0 = time.perf_counter()
        source: EntitySource = "command" if cfg.mode == "edit" and cfg.entities == "auto" else cfg.entities
        inference = infer_entities(self.domain, command, self.entity_llm, constrained=cfg.constrained, source=source,
                                   references=cfg.references, reported=cfg.reported)
        named = [e for e in inference.entities if inference.sources.get(e) == "command"]
        implied = implied_entities(self.domain, named) if "domain" in cfg.implied else {}
        available = inference.entities + list(implied)
        t1 = time.perf_counter()
        loads.append(load_seconds())
        wanted = max(cfg.shots + (cfg.model_candidates - 1 if cfg.mode == "edit" else 0),
                     cfg.retrieval_candidates if "retrieval" in cfg.generators else 0)
        voting = cfg.completion or (cfg.selects and any(dict(cfg.verifier_weights).get(name) for name in ("neighbours", "states")))
        voters = (cfg.voters or cfg.model_candidates) if voting else 0
        nearest = select_examples(self.domain, command, max(wanted, voters), self.examples, cfg.similarity) \
            if cfg.mode != "finetuned" or "retrieval" in cfg.generators or voters else []
        examples = nearest[max(0, len(nearest) - wanted):] if wanted else []  # the nearest last: the calls' and candidates' share
        # a worked example said the same way: its program adapted, chosen with no model call (cas.pipeline.templates)
        template = template_program(self.domain, command, self.examples) if "template" in cfg.generators else None
        candidates, raw_texts = self._model_candidates(command, inference.entities, examples, list(implied),
                                                       self.excluded_entities(inference),
                                                       speech_words(inference.reports)) \
            if "model" in cfg.generators and template is None else ([], [])
        t2 = time.perf_counter()
        loads.append(load_seconds())
        if template is not None:
            candidates = [Candidate("template", template[0], raw=template[1].command)]
        else:
            if "retrieval" in cfg.generators:
                candidates += retrieval_candidates(self.domain, examples, available, cfg.retrieval_candidates)
            if "keywords" in cfg.generators:
                candidates.append(keyword_candidate(self.domain, command))
        chosen, scored, evidence = 0, candidates, None
        # where the command says things come from ("from the fridge") or are ("I left them on the desk")
        sources = list(dict.fromkeys(only_after(command, inference.mentions, "from")
                                     + only_where_things_are(command, inference.mentions)))
        votes = [c.actions for c in retrieval_candidates(self.domain, nearest, available, voters)] if voters else []
        if cfg.selects and candidates:
            unnamed = [a for ex in examples for a in entity_args(self.domain, ex.actions)] + list(implied)
            evidence = command_evidence(self.domain, command, inference.entities, unnamed, votes,
                                        [report_words(r) for r in inference.reports],
                                        sources=sources,
                                        said=[(r.start, r.end) for r in inference.reports],
                                        addressed=[e for r in inference.reports for e in r.addressed])
            chosen, scored = choose(self.domain, evidence, candidates, dict(cfg.verifier_weights))
        best = scored[chosen] if scored else Candidate("none", ())
        actions, again = taken_again(self.domain, best.actions)
        actions, restart = started_over(command, actions) if cfg.restarts else (actions, [])
        limit = cfg.max_steps or self.domain.max_steps
        # the command's parts, read once for both repairs (what each asks for and names)
        parts = command_parts(self.domain, command, [(r.start, r.end) for r in inference.reports], inference.mentions) \
            if (cfg.opposites or cfg.clauses) and actions else []
        turned: list[Action] = []
        forbidden: list[Removal] = []
        if cfg.opposites and actions:
            actions, turned = turned_round(self.domain, parts, inference.mentions, actions)
            actions, taken_out = forbidden_steps(self.domain, parts, actions)
            forbidden = [Removal(format_sequence([a]), "the command says not to do it, or that it holds already", a) for a in taken_out]
            actions, undone = undone_at_once(self.domain, parts, actions)
            forbidden += [Removal(format_sequence([a]), "the next step, which the command asks for, undoes it", a) for a in undone]
        completions_added: list[Action] = []
        if cfg.completion and actions:
            opposed = (evidence or command_evidence(self.domain, command, inference.entities)).opposed
            actions, completions_added = completed(self.domain, actions, votes, limit, self.excluded_entities(inference), opposed)
        by_parts = mended(self.domain, command, parts, inference.mentions, sources, actions, limit, self._clause_steps,
                          by_words=self.orders()) if cfg.clauses and (actions or forbidden) else Mended(actions)
        actions, clauses_added, reordered = by_parts.actions, by_parts.added, list(by_parts.reordered)
        around_taking: list[Removal] = []
        if parts:  # what a small editor copies around the taking (cas.pipeline.fetching)
            actions, around_taking, unasked_move = around_the_taking(self.domain, asked_by_any(self.domain, parts),
                                                                     {m.entity for m in inference.mentions}, actions)
            if unasked_move and cfg.opposites:  # an opening only the moving used is undone at once now
                actions, reopened = undone_at_once(self.domain, parts, actions)
                around_taking += [Removal(format_sequence([a]), "it opened what only a step taken out used", a)
                                  for a in reopened]
        # (after the left-out parts, whose steps may take the thing on: "carry it ... to the bedroom")
        actions, on_the_way = left_on_the_way(self.domain, actions, inference.entities)
        turned += by_parts.turned
        clause_raw = {f"clause@{i}": text for i, text in enumerate(by_parts.sent, 1)}
        coordinated: list[Action] = []
        across: list[Action] = []
        crossed: list[Action] = []
        if cfg.coordination:
            actions, across = across_parts(self.domain, command, inference.mentions, actions)
            actions, crossed = uncrossed(self.domain, command, inference.mentions, actions)
            actions, coordinated = expand_coordination(self.domain, command, inference.mentions, actions,
                                                       limit, cfg.constrained and cfg.statics)
        swapped: list[Action] = []
        if cfg.roles and actions:
            actions, swapped = put_in_their_roles(self.domain, command, inference.mentions, actions)
            actions, sent_home = put_away(self.domain, command, inference.mentions, actions)
            swapped += sent_home
        gave: list[Action] = []
        handed: list[Removal] = []
        if cfg.recipients and actions:
            actions, gave, replaced = given(self.domain, command, inference.mentions, actions, limit, sources)
            handed = [Removal(format_sequence([a]), "it leaves the thing at a place where the command gives it to someone, "
                              "where it comes from, or where the step before left it (or opens and closes what only such a step "
                              "used)", a) for a in replaced]
        fetched: list[Action] = []
        if actions and self.fetches():
            actions, fetched = with_fetches(self.domain, actions, limit)
        arrivals: list[Action] = []
        went_on: list[Action] = []
        before_the_way = actions
        if actions and self.arrives():
            actions, arrivals, went_on = self._with_the_way(command, inference, actions, limit)
        # a robot that holds one thing: each coordinated thing in turn, where the PDDL runs that better
        # (whoever wrote the copies: coordination, or the keyword reading of "the small box and the tape")
        if actions and (self.repairs_runs() or (self.fetches() and bool(self.domain.pddl))):
            alone = one_at_a_time(self.domain, command, inference.mentions, before_the_way)
            if alone != before_the_way:
                other = self._with_the_way(command, inference, alone, limit) if self.arrives() else (alone, [], [])
                if faults(self.domain, other[0]) < faults(self.domain, actions):
                    actions, arrivals, went_on = other
        idle = [Removal(format_sequence([a]), "the robot does nothing there (it goes on elsewhere at once, or is there already)", a)
                for a in went_on]
        if actions and self.orders():
            actions, moved = runnable_order(self.domain, actions)
            reordered += [a for a in moved if a not in reordered]
        runnable: list[dict] = []
        if actions and self.repairs_runs():
            told = command_locations(self.domain, command, inference.mentions, places(self.domain))
            repaired = made_runnable(self.domain, actions, detours=cfg.runnable == "fill", moved=told)
            actions, runnable = repaired.actions, repaired.changes
        silent: list[Action] = []
        if cfg.reported and actions:
            actions = spoken(self.domain, command, actions, inference.reports, inference.mentions)
            actions = phrased(self.domain, command, actions, inference.mentions,
                              self.domain.examples if self.examples is None else self.examples)
            actions = without_addressee(self.domain, command, actions, inference.mentions, inference.reports)
            actions = interjected(self.domain, command, actions, inference.mentions, inference.reports)
            actions = renamed(self.domain, command, actions)
            actions, silent = said_nothing(self.domain, command, actions, inference.reports)
        actions, brought_together = without_repeats(actions, self.domain)
        actions, taken_up = taken_up_at_the_end(self.domain, actions)
        t3 = time.perf_counter()
        completions = raw_texts
        return PipelineResult(
            command=command,
            domain=self.domain.name,
            model=self.llm.model_id,
            entities=available,
            actions=actions,
            removed=list(best.removed) + restart + forbidden + by_parts.removals() + handed + idle +
            [Removal(format_sequence([a]), "it says nothing but names, and the command asks for no speech", a) for a in silent] +
            around_taking +
            [Removal(format_sequence([a]), "the program ends by taking up again what it took and used or put down", a)
             for a in taken_up] +
            [Removal(format_sequence([a]), "it takes two things the command names together, in two parts", a) for a in across] +
            [Removal(format_sequence([a]), "it mixes two pairs the command names (done instead on the pair of its first "
                     "entity), or does the second pair's alone where the program does the first together", a) for a in crossed] +
            [Removal(format_sequence([a]), "the thing is in hand already (taken before, and no step since let it go)", a) for a in again]
            + [Removal(format_sequence([a]), "it leaves the thing where the command does not say, and the next step on it takes "
                       "it elsewhere (or opens or closes what only that step used)", a) for a in on_the_way]
            + brought_together,
            raw={"entities": inference.completion.text if inference.completion else "",
                 "translation": completions[0].text if completions else "",
                 **({f"translation@{i + 1}": c.text for i, c in enumerate(completions[1:], 1)} if len(completions) > 1 else {}),
                 **clause_raw},
            unresolved_entities=inference.unresolved,
            entity_sources={**inference.sources, **{e: "implied" for e in implied}},
            implied_entities=implied,
            provenance=provenance_of(inference.mentions, actions),
            timings={"load": loads[2] - loads[0], "entities": t1 - t0 - (loads[1] - loads[0]),
                     "translation": t2 - t1 - (loads[2] - loads[1]), "postprocess": t3 - t2, "total": t3 - t0},
            cached=all(c.cached for c in completions) and (inference.completion is None or inference.completion.cached),
            candidates=[c.to_dict() for c in scored] if cfg.selects else [],
            chosen=best.source,
            coordinated=coordinated,
            completed=completions_added,
            clauses_added=clauses_added,
            reordered=reordered,
            turned=turned,
            swapped=swapped,
            runnable=runnable,
            given=gave,
            arrived=arrivals,
            fetched=fetched,
            reported_speech=[r.text for r in inference.reports],
            reported_entities=inference.reported_only,
            unknown_words=unknown_words(self.domain, command, inference.mentions, inference.reports),
        )

    def _translate_via(self, command: str) -> PipelineResult:
        """The command translated in `config.via`'s domain, the program mapped into this one."""
        from dataclasses import replace

        from cas.domain.load import load_domain

        cfg = self.config
        if self._via is None:
            self._via = Pipeline(load_domain(cfg.via or ""), self.llm, replace(cfg, via=None),
                                 entity_llm=self.entity_llm, examples=self.examples)
        inner = self._via.translate(command)
        t0 = time.perf_counter()
        actions, removed = map_program(inner.actions, self._via.domain, self.domain)
        # the source domain's removals were placed among its kept actions, some of which did not map
        dropped = [r.at + i for i, r in enumerate(removed) if r.at is not None]
        earlier = [replace(r, at=None if r.at is None else r.at - sum(1 for d in dropped if d < r.at))
                   for r in inner.removed]
        raw = {**inner.raw, "via": f"{cfg.via}: {format_sequence(inner.actions)}"}
        timings = {**inner.timings, "transfer": time.perf_counter() - t0}
        timings["total"] = timings.get("total", 0.0) + timings["transfer"]
        mentions = resolver_for(self.domain).mentions(command)
        return replace(inner, domain=self.domain.name, entities=list(dict.fromkeys(entity_args(self.domain, actions))), actions=actions,
                       removed=earlier + removed, raw=raw, timings=timings, provenance=provenance_of(mentions, actions),
                       unknown_words=unknown_words(self.domain, command, mentions))

    def _clause_steps(self, clause: str) -> list[Action]:
        """The steps of one left-out clause: the clause translated by this pipeline with `clauses` off
        (so a clause is never split again), without the way to places, and with the fetch step only
        where this pipeline puts it in itself. A clause the pipeline refuses gives no steps."""
        from dataclasses import replace

        if self._clause is None:
            alone = replace(self.config, clauses=False, runnable="off", arrive="off", recipients=False,
                            fetch="on" if self.fetches() else "off")
            self._clause = Pipeline(self.domain, self.llm, alone,
                                    entity_llm=self.entity_llm, examples=self.examples)
        try:
            return self._clause.translate(clause).actions
        except BadInputError:
            return []

    def _with_the_way(self, command: str, inference: EntityInference, actions: list[Action],
                      limit: int) -> tuple[list[Action], list[Action], list[Action]]:
        """The way to each place and the search for each person (`+arrive`): the program, the steps
        added, and the program's own moves taken out."""
        actions, arrivals, went_on = arrived(self.domain, command, inference.mentions, inference.reports, actions, limit)
        actions, searches = looked_for(self.domain, command, inference.mentions, inference.reports, actions, limit)
        return actions, arrivals + searches, went_on

    def repairs_runs(self) -> bool:
        """Whether programs are made runnable step by step (`runnable`; auto: where the domain's people
        write every step, read once from the domain file: its `plan_style` or its worked examples)."""
        if self.config.runnable != "auto":
            return self.config.runnable != "off"
        return writes_every_step(self.domain)  # read once per domain (Domain.derived)

    def arrives(self) -> bool:
        """Whether the way to each place is put in (`arrive`; auto: `arrives_by_default`, in a domain
        with a navigation action and either no PDDL model or one whose people write every step)."""
        if self.config.arrive != "auto":
            return self.config.arrive == "on"
        return arrives_by_default(self.domain)

    def orders(self) -> bool:
        """Whether the program's steps are put in an order the PDDL runs better (`order`; auto: where
        the domain has PDDL and its people write key steps, read once from the domain file; where they
        write every step, `+runnable` orders what it puts in, and turning it off orders nothing)."""
        if self.config.order != "auto":
            return self.config.order == "on"
        return bool(self.domain.pddl) and not writes_every_step(self.domain)

    def fetches(self) -> bool:
        """Whether the fetch step is put before a carried step on a thing nothing took (`fetch`; auto:
        where the way to places, which fetches things where they are found, is off, or reads no fetch
        step: a domain whose worked examples never go anywhere)."""
        if self.config.fetch != "auto":
            return self.config.fetch == "on"
        return not self.arrives() or arrivals_of(self.domain).fetch is None

    def excluded_entities(self, inference: EntityInference) -> list[str]:
        """The entities no edit's grammar offers, even where a neighbour's program uses them: those the
        command names only as something to say, and (with `references`) the other numbered instances of
        what it names (`roommate_2` where it says "your roommate")."""
        named = [e for e in inference.entities if inference.sources.get(e) == "command"]
        return inference.reported_only + (other_instances(self.domain, named) if self.config.references else [])

    def model_calls(self, entities: list[str], examples: list[Example], implied: list[str],
                    excluded: Sequence[str] = ()) -> list[tuple[list[Example], list[str]]]:
        """The model calls a command gets, each as (the examples its prompt shows, the entities its grammar
        offers): one call, or in edit mode one per neighbour, nearest first, with that neighbour's entities
        (but not the `excluded`: what the command names only as something to say)."""
        cfg = self.config
        if cfg.mode != "edit":
            shown = examples[-cfg.shots:] if cfg.shots and cfg.mode == "pretrained" else []
            return [(shown, list(dict.fromkeys(entities + implied)))]
        calls = []
        nearest_first = examples[::-1]
        per_call = max(1, cfg.shots)
        for rank in range(1, min(cfg.model_candidates, len(examples)) + 1):
            shown = nearest_first[rank - 1:rank - 1 + per_call][::-1]
            extra = [a for ex in shown for a in entity_args(self.domain, ex.actions)
                     if a not in excluded] if "neighbours" in cfg.implied else []
            calls.append((shown, list(dict.fromkeys(entities + implied + extra))))
        return calls or [([], list(dict.fromkeys(entities + implied)))]

    def _model_candidates(self, command: str, entities: list[str], examples: list[Example], implied: list[str],
                          excluded: Sequence[str] = (), speech: list[str] | None = None):
        """The model's candidate(s): one call, or in edit mode one call per neighbour (nearest first),
        each prompt showing that neighbour and offering its entities to the grammar. `implied` (the
        domain's) go to every call's grammar; every prompt lists only `entities`, as at training.
        `excluded`: entities no grammar offers; `speech`: the words say/ask may use (None: the command's)."""
        cfg = self.config
        calls = self.model_calls(entities, examples, implied, excluded)
        out: list[Candidate] = []
        completions = []
        weights = dict(cfg.verifier_weights)
        for rank, (shown, allowed) in enumerate(calls, 1):
            if cfg.generators == ("model",) and settled(self.domain, weights, out, len(calls), cfg.settle):
                break  # the consensus is decided: the last edit could not change the choice (or, with settle, hardly)
            _, completion = generate(self.domain, self.llm, command, allowed, cfg.mode, cfg.constrained, shown,
                                     cfg.max_steps, strict_entities=cfg.strict_entities,
                                     speech_from_command=cfg.speech_from_command, prompt_entities=entities,
                                     statics=cfg.statics, speech_words=speech)
            actions, removed = ground(self.domain, parse_output(completion.text))
            if cfg.loops:
                actions, looped = without_loops(actions)
                removed += looped
            limit = cfg.max_steps or self.domain.max_steps  # the grammar caps a constrained answer; this, a free one
            removed += [Removal(format_sequence([a]), f"beyond the step limit ({limit})", a, limit) for a in actions[limit:]]
            actions = actions[:limit]
            out.append(Candidate("model" if rank == 1 else f"model@{rank}", tuple(actions), tuple(removed), completion.text))
            completions.append(completion)
        return out, completions
