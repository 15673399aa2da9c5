"""The shape of a domain file, declared once: the loader validates against it, and the JSON Schema that
editors read for completion (`cas domain --schema`, data/domain.schema.json) is generated from it.

Why our own few node kinds rather than a schema library: the loader must report every wrong value at
once, each with the key's path (`entities.room[0].aliases`) and a message a user understands ("must
be a list of strings, not a number"), and the JSON Schema must say the same thing; both come from the
same `Spec` objects below. What the shape cannot say (a type that exists, an alias used twice, an
example that is admissible) the loader checks after this.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass, field
from typing import Any

NAME_PATTERN = r"^[a-z][a-z0-9_]*$"
_NAME = re.compile(NAME_PATTERN)
Problem = tuple[tuple[Any, ...], str]  # (path, message)
PLAN_STYLES = ("key_steps", "every_step")  # each has its sentence in cas/pipeline/prompts/style_*.txt


def _kind(value: Any) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({str(value).lower()}; quote it to mean the word)"
    if isinstance(value, (int, float)):
        return f"a number ({value})"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return type(value).__name__


class Spec:
    """One node of the shape: what it accepts (`check`), its name in messages (`what`), its JSON Schema."""

    description: str = ""
    what: str = "a value"

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        raise NotImplementedError

    def accepts_kind(self, value: Any) -> bool:
        """Whether `value` is of this spec's kind at all (a OneOf picks its alternative by kind)."""
        raise NotImplementedError

    def schema(self) -> dict:
        raise NotImplementedError

    def _with_description(self, out: dict) -> dict:
        return {**out, "description": self.description} if self.description else out


@dataclass
class Str(Spec):
    description: str = ""
    name: bool = False  # a lower_snake_case name
    enum: tuple[str, ...] = ()

    @property
    def what(self) -> str:  # type: ignore[override]
        if self.enum:
            return " or ".join(f"'{e}'" for e in self.enum)
        return "a lower_snake_case name" if self.name else "a string"

    def accepts_kind(self, value: Any) -> bool:
        return isinstance(value, str)

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        if not isinstance(value, str):
            return [(path, f"must be {self.what}, not {_kind(value)}")]
        if self.name and not _NAME.match(value):
            return [(path, f"'{value}' must be lower_snake_case (letters, digits, underscores)")]
        if self.enum and value not in self.enum:
            return [(path, f"'{value}' must be {self.what}")]
        return []

    def schema(self) -> dict:
        out: dict = {"type": "string"}
        if self.name:
            out["pattern"] = NAME_PATTERN
        if self.enum:
            out["enum"] = list(self.enum)
        return self._with_description(out)


@dataclass
class Bool(Spec):
    description: str = ""
    what: str = "true or false"

    def accepts_kind(self, value: Any) -> bool:
        return isinstance(value, bool)

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        return [] if isinstance(value, bool) else [(path, f"must be {self.what}, not {_kind(value)}")]

    def schema(self) -> dict:
        return self._with_description({"type": "boolean"})


@dataclass
class Int(Spec):
    description: str = ""
    minimum: int | None = None

    @property
    def what(self) -> str:  # type: ignore[override]
        return "a whole number" + (f" of at least {self.minimum}" if self.minimum is not None else "")

    def accepts_kind(self, value: Any) -> bool:
        return isinstance(value, int) and not isinstance(value, bool)

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        if not self.accepts_kind(value) or (self.minimum is not None and value < self.minimum):
            return [(path, f"must be {self.what}, not {_kind(value)}")]
        return []

    def schema(self) -> dict:
        out: dict = {"type": "integer"}
        if self.minimum is not None:
            out["minimum"] = self.minimum
        return self._with_description(out)


@dataclass
class Null(Spec):
    what: str = "null"

    def accepts_kind(self, value: Any) -> bool:
        return value is None

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        return [] if value is None else [(path, f"must be null, not {_kind(value)}")]

    def schema(self) -> dict:
        return {"type": "null"}


@dataclass
class List(Spec):
    item: Spec
    description: str = ""

    @property
    def what(self) -> str:  # type: ignore[override]
        return f"a list of {self.item.what.removeprefix('a ').removeprefix('an ')}s" \
            if self.item.what.startswith(("a ", "an ")) and " or " not in self.item.what else "a list"

    def accepts_kind(self, value: Any) -> bool:
        return isinstance(value, list)

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        if not isinstance(value, list):
            return [(path, f"must be {self.what}, not {_kind(value)}")]
        return [p for i, v in enumerate(value) for p in self.item.check(v, (*path, i))]

    def schema(self) -> dict:
        return self._with_description({"type": "array", "items": self.item.schema()})


@dataclass
class Map(Spec):
    """A mapping from names (its keys: `key`) to values of one shape."""

    value: Spec
    description: str = ""
    key: Str = field(default_factory=lambda: Str(name=True))
    what: str = "a mapping"

    def accepts_kind(self, value: Any) -> bool:
        return isinstance(value, dict)

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        if not isinstance(value, dict):
            return [(path, f"must be {self.what}, not {_kind(value)}")]
        out = []
        for k, v in value.items():
            out += [((*path, k), f"key {m}") for _, m in self.key.check(k, (*path, k))]
            out += self.value.check(v, (*path, k))
        return out

    def schema(self) -> dict:
        key = self.key.schema()
        key.pop("description", None)
        out = {"type": "object", "additionalProperties": self.value.schema()}
        if "pattern" in key:
            out["propertyNames"] = {"pattern": key["pattern"]}
        return self._with_description(out)


@dataclass
class Obj(Spec):
    """A mapping with known keys (unknown ones are errors: a misspelt key would otherwise do nothing)."""

    fields: dict[str, Spec]
    required: tuple[str, ...] = ()
    description: str = ""
    what: str = "a mapping"

    def accepts_kind(self, value: Any) -> bool:
        return isinstance(value, dict)

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        if not isinstance(value, dict):
            return [(path, f"must be {self.what} with keys {', '.join(self.fields)}, not {_kind(value)}")]
        out = [(path, f"missing required key '{k}'") for k in self.required if k not in value]
        for k, v in value.items():
            spec = self.fields.get(k) if isinstance(k, str) else None
            if spec is None:
                out.append(((*path, k), f"unknown key '{k}' (known: {', '.join(self.fields)})"))
            else:
                out += spec.check(v, (*path, k))
        return out

    def schema(self) -> dict:
        out: dict = {"type": "object", "properties": {k: s.schema() for k, s in self.fields.items()},
                     "additionalProperties": False}
        if self.required:
            out["required"] = list(self.required)
        return self._with_description(out)


@dataclass
class OneOf(Spec):
    """One of several shapes, told apart by kind (a string or a mapping...): a value is checked against
    the first alternative of its kind, so a wrong mapping gets that mapping's own messages."""

    alternatives: tuple[Spec, ...]
    description: str = ""

    @property
    def what(self) -> str:  # type: ignore[override]
        return " or ".join(a.what for a in self.alternatives)

    def accepts_kind(self, value: Any) -> bool:
        return any(a.accepts_kind(value) for a in self.alternatives)

    def check(self, value: Any, path: tuple[Any, ...]) -> list[Problem]:
        for alt in self.alternatives:
            if alt.accepts_kind(value):
                return alt.check(value, path)
        return [(path, f"must be {self.what}, not {_kind(value)}")]

    def schema(self) -> dict:
        return self._with_description({"anyOf": [a.schema() for a in self.alternatives]})


def optional(spec: Spec) -> OneOf:
    """`spec`, or left empty (`key:` with nothing after it reads as null in YAML)."""
    return OneOf((spec, Null()), description=spec.description)


def format_path(path: tuple[Any, ...]) -> str:
    """`("entities", "room", 0, "aliases")` -> `entities.room[0].aliases`."""
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


# --- the domain file -------------------------------------------------------------------------------
_STRINGS = List(Str())
_TYPE_REF = OneOf((Str(name=True), List(Str(name=True))))

ENTITY = OneOf((
    Str(name=True, description="An entity name (lower_snake_case)."),
    Obj({
        "name": Str(name=True, description="The entity's name, as programs write it (lower_snake_case)."),
        "aliases": List(Str(), description="Other words for it in commands (`fridge` for refrigerator); "
                                           "no two entities may share one, and none may be another's name."),
        "types": List(Str(name=True), description="Further types besides the group it is listed under "
                                                  "(a cup under `item` with `types: [container]` is both)."),
        "plural": OneOf((Str(), _STRINGS), description="The plural of its name where the English rules "
                                                       "(-s, -es, -ies, common irregulars) get it wrong."),
        "location": Str(name=True, description="Where it is found (another entity, a place): the robot goes "
                                               "there before acting on it. With PDDL the initial state says "
                                               "it too; this wins."),
    }, required=("name",), description="An entity with aliases, further types, a plural or a location."),
), description="An entity: its name, or a mapping {name, aliases, types, plural, location}.")

PARAM = Obj({
    "name": Str(description="The parameter's name, as the action's signature shows it."),
    "types": OneOf((Str(name=True), List(Str(name=True))),
                   description="The entity types it accepts (subtypes too), or `text` (free speech), or `any`."),
    "type": OneOf((Str(name=True), List(Str(name=True))), description="Same as `types`."),
    "optional": Bool(description="Whether a program may leave it out (only after the required ones)."),
}, required=("name",), description="A parameter of an action.")

ACTION = optional(Obj({
    "description": Str(description="What the action does, in a few words (shown in prompts)."),
    "params": optional(List(PARAM, description="The action's parameters, in order.")),
    "keywords": optional(List(Str(), description="Verbs of raw model output that mean this action.")),
    "extraneous": Bool(description="Post-processing removes it (an action that does nothing)."),
    "role": Str(enum=("navigation", "search"),
                description="`navigation`: brings the robot to its first argument; `search`: looks for the person "
                            "it takes, where nothing says where they are."),
    "kind": Str(name=True, description="What sort of action it is (`moving`, `handling`, `talking`...): the "
                                       "editor's palette category. Default: its `role`, else `other`."),
}, description="An action of the robot."))

EXAMPLE = Obj({
    "command": Str(description="What a person says."),
    "actions": OneOf((Str(), _STRINGS), description="The human-like program: `grab(soda) deliver(soda, user)`."),
}, required=("command", "actions"), description="A worked example for few-shot prompts.")

PDDL = OneOf((
    Str(description="The PDDL domain file, relative to this file."),
    Obj({
        "domain": Str(description="The PDDL domain file, relative to this file."),
        "text": Str(description="The PDDL domain itself, inline."),
        "init": List(OneOf((Str(), _STRINGS)), description="Initial facts: `item_at phone table`."),
        "fact_map": Map(optional(Str()), key=Str(), description="Initial-state record -> predicate (null drops it)."),
        "scope": Str(enum=("all", "mentioned"), description="`mentioned`: ground over what a program names."),
        "always": List(Str(name=True), description="With scope mentioned: types whose entities are always grounded."),
        "measure": List(Str(), description="The predicates the final-state measure compares."),
    }, description="PDDL semantics: the domain file and the initial state."),
), description="PDDL semantics for the evaluator and the editor's checks.")

PHRASES = Obj({
    "types": Map(Str(), description="A type in words, as what its entities are: `item: something the robot "
                                    "can pick up` (\"a car is not something the robot can pick up\")."),
    "facts": Map(Str(), description="A PDDL predicate as a sentence in the present tense, `{1}`, `{2}` its "
                                    "arguments: `robot_at: the robot is at {1}`."),
    "entities": Map(Str(), description="An entity in words where its name with spaces is not right: `user: you`."),
}, description="How the editor's checks and step-through view say things in plain words (all optional).")

DOMAIN = Obj({
    "name": Str(description="The domain's name."),
    "description": Str(description="One line about the robot and the place."),
    "default_model": Str(description="What `--model default` means in this domain (a model spec)."),
    "plan_style": Str(enum=PLAN_STYLES, description="How people write plans here, and so how the pretrained prompt "
                      "asks for one: `key_steps` (the few a person writes; the prompt's default) or `every_step` (each "
                      "step, as a planner writes them; steps that cannot run are then repaired, `+runnable=auto`)."),
    "max_steps": Int(minimum=1, description="The most steps a plan may have (default 8); `--max-steps` overrides it."),
    "types": optional(Map(optional(Str(name=True)), description="Each type and its parent type (null for a root).")),
    "entities": Map(optional(List(ENTITY)), description="The entities, grouped by (primary) type."),
    "instances": optional(Map(Int(minimum=2), description="Further instances of an entity: `plate: 3` -> plate_2, plate_3.")),
    "actions": Map(ACTION, description="The robot's actions by name."),
    "kinds": List(Str(name=True), description="The order of the actions' kinds in the editor's palette "
                                              "(kinds it leaves out follow, in the order the actions have them)."),
    "examples": optional(List(EXAMPLE, description="Worked examples (commands and their programs).")),
    "pddl": PDDL,
    "phrases": PHRASES,
}, required=("name", "entities", "actions"), description="A CAS domain file (docs/domain-format.md).")


def json_schema() -> dict:
    """The JSON Schema of a domain file, for editors (YAML language servers read JSON Schema)."""
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": "CAS domain file", **DOMAIN.schema()}


def json_schema_text() -> str:
    return json.dumps(json_schema(), indent=2, ensure_ascii=False) + "\n"


def validate(data: Any) -> list[Problem]:
    """Every place where `data` (a parsed domain file) does not have the shape of a domain file."""
    return DOMAIN.check(data, ())
