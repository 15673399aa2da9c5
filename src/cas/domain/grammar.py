"""Constraints derived from a domain, so that constrained output is admissible by construction.

One walk over the domain decides what may be written (`sequence_constraint`, `entity_list_constraint`).
Its result renders itself in the form a server understands: GBNF (`.gbnf()`: llama.cpp, in-process or
its server) or a JSON schema (`.json_schema()`: Ollama's `format`, OpenAI's `response_format`, vLLM's
`structured_outputs`), and reads a JSON answer back into the text form the parser reads
(`.from_json()`), so that a JSON server's answer goes down the same path as llama.cpp's. Which form a
server gets is the backend's business (`cas.llm.base`); what is allowed is decided here, once.

The sequence, as GBNF: 1..max_steps lines `name(args)`, each argument drawn from the entities that fit
its parameter's types (free text quoted for `text`), ended by a blank line: without a terminator, a
model fills every optional line (see docs/architecture.md). As JSON:
`{"steps": [{"action": "deliver", "args": {"object": "phone", "recipient": "roommate"}}]}`, 1..max_steps
steps, each one of the same actions, each argument an enum of the same entities (shared `$defs`, as the
GBNF shares its entity rules) and free text a pattern of the same words.
The entity list: `a, b, c` over the domain's entity names, or `{"entities": ["a", "b", "c"]}`.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

from cas.domain.model import Domain, Parameter
from cas.domain.statics import StaticCheck, StaticRequirements, static_requirements

TEXT_RULE = 'text ::= "\\"" [^"\\\\\\n]{1,80} "\\""'
TEXT = "text"  # the rule (and `$defs` entry) of free text
MAX_TEXT_WORDS = 200
_ANY_TEXT_PATTERN = '^[^"\\\\\\n]{1,80}$'  # what TEXT_RULE allows between its quotes
_REGEX_SPECIAL = re.compile(r"([\\^$.|?*+()\[\]{}/])")


def _literal(value: str) -> str:
    return json.dumps(value)


def _rule_name(raw: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", raw.lower()).strip("-") or "x"


@dataclass(frozen=True)
class Slot:
    """One argument of a writable action: a parameter and the rule it is drawn from (an entity set, or
    free text)."""

    param: str
    rule: str
    optional: bool


@dataclass(frozen=True)
class ActionForm:
    """A writable action: its name, its GBNF rule and its argument slots (in parameter order)."""

    name: str
    rule: str
    slots: tuple[Slot, ...]


@dataclass(frozen=True)
class SequenceConstraint:
    """What an action sequence may be: the writable actions, the entity sets their arguments draw from,
    the words free text is made of (none: any text up to 80 characters) and the number of steps.
    `layout` is the order the walk met the rules in, which the GBNF keeps (it is part of the response
    cache's key)."""

    actions: tuple[ActionForm, ...]
    entity_sets: tuple[tuple[str, tuple[str, ...]], ...]
    words: tuple[str, ...]
    max_steps: int
    layout: tuple[str, ...]

    def gbnf(self) -> str:
        sets = dict(self.entity_sets)
        bodies = {form.rule: _action_body(form) for form in self.actions}
        head = [f'root ::= (step "\\n"){{1,{self.max_steps}}} "\\n"',
                "step ::= " + " | ".join(form.rule for form in self.actions),
                _text_rule(self.words)]
        lines = [f"{name} ::= {bodies[name] if name in bodies else _alternatives(sets[name])}" for name in self.layout]
        return "\n".join(head + lines) + "\n"

    def json_schema(self) -> dict:
        used = {slot.rule for form in self.actions for slot in form.slots}
        defs: dict[str, dict] = {name: {"type": "string", "enum": list(names or ("none",))}
                                 for name, names in self.entity_sets if name in used}
        if TEXT in used:
            defs[TEXT] = {"type": "string", "pattern": _text_pattern(self.words)}
        steps = {"type": "array", "items": {"anyOf": [_step_schema(form) for form in self.actions]},
                 "minItems": 1, "maxItems": self.max_steps}
        schema: dict = {"type": "object", "properties": {"steps": steps}, "required": ["steps"],
                        "additionalProperties": False}
        if defs:
            schema["$defs"] = defs
        return schema

    def from_json(self, text: str) -> str:
        """`{"steps": [...]}` -> one `name(args)` line a step, arguments in parameter order and free text
        quoted, as the GBNF writes them. Text that is not such JSON (a server that ignored the schema)
        is returned as it is, for the lenient parser."""
        data = _json_object(text)
        steps = data.get("steps") if data is not None else None
        if not isinstance(steps, list):
            return text
        forms = {form.name: form for form in self.actions}
        return "\n".join(_step_text(step, forms) for step in steps)


def _alternatives(names: tuple[str, ...]) -> str:
    return " | ".join(_literal(n) for n in names) if names else '"none"'


def _action_body(form: ActionForm) -> str:
    """`"name(" arg ", " arg ")"`; an optional argument may be left out."""
    parts = []
    for i, slot in enumerate(form.slots):
        piece = f"{_literal(', ')} {slot.rule}" if i else slot.rule
        parts.append(f"({piece})?" if slot.optional else piece)
    return " ".join([_literal(form.name + "(")] + parts + [_literal(")")])


def _text_rule(words: tuple[str, ...]) -> str:
    if not words:
        return TEXT_RULE
    return ('text ::= "\\"" word (" " word){0,11} [.!?]? "\\""\n'
            f"word ::= {' | '.join(_literal(w) for w in words)}")


def _text_pattern(words: tuple[str, ...]) -> str:
    """The regular expression of what `_text_rule` allows between the quotes, anchored and without `(?:`
    (llama.cpp's schema converter, which Ollama uses, reads no other)."""
    if not words:
        return _ANY_TEXT_PATTERN
    word = "(" + "|".join(_REGEX_SPECIAL.sub(r"\\\1", w) for w in words) + ")"
    return f"^{word}( {word}){{0,11}}[.!?]?$"


def _step_schema(form: ActionForm) -> dict:
    properties: dict = {"action": {"type": "string", "enum": [form.name]}}
    if form.slots:
        args = {}
        for slot in form.slots:
            ref = {"$ref": f"#/$defs/{slot.rule}"}
            args[slot.param] = {"anyOf": [ref, {"type": "null"}]} if slot.optional else ref
        properties["args"] = {"type": "object", "properties": args, "required": list(args), "additionalProperties": False}
    return {"type": "object", "properties": properties, "required": list(properties), "additionalProperties": False}


def _json_object(text: str) -> dict | None:
    try:
        data = json.loads(text)
    except ValueError:
        return None
    return data if isinstance(data, dict) else None


def _step_text(step, forms: dict[str, ActionForm]) -> str:
    """One step as `name(args)`; a step outside the constraint is written as well as it can be (for
    post-processing to judge and report), never dropped here."""
    if not isinstance(step, dict) or not isinstance(step.get("action"), str):
        return json.dumps(step)
    name = step["action"]
    given = step.get("args")
    args: dict = given if isinstance(given, dict) else {}
    form = forms.get(name)
    values = [] if form is None else [_quote(args[s.param]) if s.rule == TEXT else str(args[s.param])
                                      for s in form.slots if args.get(s.param) is not None]
    if not values:  # an action or argument names outside the schema: the values as they came
        values = [str(v) for v in args.values() if v is not None]
    return f"{name}({', '.join(values)})"


def _quote(value) -> str:
    """Free text as the GBNF writes it: quoted, with no quote, backslash or line break inside."""
    return '"' + " ".join(re.sub(r'["\\\n]', " ", str(value)).split()) + '"'


def sequence_constraint(domain: Domain, entities: list[str] | None = None, max_steps: int | None = None,
                        strict: bool = False, text_words: list[str] | None = None,
                        statics: bool = True) -> SequenceConstraint:
    """What an action sequence may be.

    With `entities`, each argument is limited to those of them that fit. A parameter that none of
    them fits falls back to every fitting entity of the domain, unless `strict`: then the actions
    that cannot be written with these entities are left out (a tiny model otherwise fills the gap
    with whatever entity comes first). With `text_words`, free text (what `say` says) is made of
    those words only, normally the command's own: people write `say("phone call")`, and a small model
    otherwise copies the speech of the examples. With `statics`, an argument is also limited to the
    entities the static part of the action's PDDL precondition allows (`open` takes what is `openable`:
    cas.domain.statics), so no step is written that no state could allow. `max_steps` None: the domain's.
    """
    preferred = set(entities or [])
    walk = _walk(domain, preferred, strict=strict and bool(preferred), statics=statics)
    if not walk.forms:  # nothing writable with these entities alone: fall back to the loose constraint
        walk = _walk(domain, preferred, strict=False, statics=statics)
    words = tuple(dict.fromkeys(w for w in (text_words or []) if w and '"' not in w and "\\" not in w))[:MAX_TEXT_WORDS]
    return SequenceConstraint(tuple(walk.forms), tuple(walk.sets.items()), words, max_steps or domain.max_steps,
                              tuple(walk.layout))


def sequence_grammar(domain: Domain, entities: list[str] | None = None, max_steps: int | None = None,
                     strict: bool = False, text_words: list[str] | None = None, statics: bool = True) -> str:
    """The GBNF of `sequence_constraint` (same arguments)."""
    return sequence_constraint(domain, entities, max_steps, strict, text_words, statics).gbnf()


class _Walk:
    """The writable actions of a domain and the entity sets they use, in the order they were met."""

    def __init__(self) -> None:
        self.forms: list[ActionForm] = []
        self.sets: dict[str, tuple[str, ...]] = {}
        self.layout: list[str] = []


def _walk(domain: Domain, preferred: set[str], strict: bool, statics: bool = True) -> _Walk:
    walk = _Walk()
    requirements = static_requirements(domain) if statics else None
    for schema in domain.actions.values():
        if schema.extraneous:  # post-processing would remove it anyway
            continue
        slots = _slots(domain, schema, preferred, walk, strict, requirements)
        if slots is not None:
            form = ActionForm(schema.name, f"act-{_rule_name(schema.name)}", slots)
            walk.forms.append(form)
            walk.layout.append(form.rule)
    return walk


def _slots(domain: Domain, schema, preferred: set[str], walk: _Walk, strict: bool,
           requirements: StaticRequirements | None = None) -> tuple[Slot, ...] | None:
    """The action's argument slots, or None when a required argument has no entity to take (an
    optional one that has none ends the list)."""
    slots = []
    for index, param in enumerate(schema.params):
        check = requirements.check(schema.name, index) if requirements else None
        rule = _param_rule(domain, param, preferred, walk, strict, check)
        if rule is None:
            if param.optional:
                break
            return None
        slots.append(Slot(param.name, rule, param.optional))
    return tuple(slots)


def command_words(command: str) -> list[str]:
    """The words a `say` may use when speech is drawn from the command: its own words, as written."""
    return re.findall(r"[\w']+", command)


def _param_rule(domain: Domain, param: Parameter, preferred: set[str], walk: _Walk, strict: bool = False,
                check: StaticCheck | None = None) -> str | None:
    """The rule for one parameter: the entities that fit it (and pass `check`), the preferred ones
    where any fit; None when `strict` and no preferred one fits, or when `check` leaves none."""
    if param.is_text:
        return TEXT
    names = domain.candidates(param)
    if check is not None:
        names = [n for n in names if check(n)]
        if not names:
            return None
    narrowed = [n for n in names if n in preferred]
    if strict and not narrowed:
        return None
    names = narrowed or names
    key = f"ent-{_rule_name('-'.join(param.types))}-{'p' if narrowed else 'all'}"
    if check is not None:
        key += f"-{_rule_name(check.key)}"
    if key not in walk.sets:
        walk.sets[key] = tuple(names)
        walk.layout.append(key)
    return key


@dataclass(frozen=True)
class EntityListConstraint:
    """A comma-separated list of 1..max_entities known entities (entity inference's answer)."""

    entities: tuple[str, ...]
    max_entities: int

    def gbnf(self) -> str:
        return (f'root ::= ent (", " ent){{0,{self.max_entities - 1}}} "\\n"\n'
                f"ent ::= {_alternatives(self.entities)}\n")

    def json_schema(self) -> dict:
        items = {"type": "string", "enum": list(self.entities)}
        return {"type": "object", "additionalProperties": False, "required": ["entities"],
                "properties": {"entities": {"type": "array", "items": items, "minItems": 1, "maxItems": self.max_entities}}}

    def from_json(self, text: str) -> str:
        data = _json_object(text)
        names = data.get("entities") if data is not None else None
        if not isinstance(names, list):
            return text
        return ", ".join(str(n) for n in names)


def entity_list_constraint(domain: Domain, max_entities: int = 6) -> EntityListConstraint:
    return EntityListConstraint(tuple(domain.entities), max_entities)


def entity_list_grammar(domain: Domain, max_entities: int = 6) -> str:
    """GBNF for `a, b, c` over the domain's entity names, ended by a newline."""
    return entity_list_constraint(domain, max_entities).gbnf()
