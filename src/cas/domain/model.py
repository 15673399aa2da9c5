"""The domain model: typed entities and actions, with the queries the pipeline needs.

A parameter accepts a list of entity types (a type accepts its subtypes) or the built-in `text`
type (free speech, as in `say("...")`). `any` accepts every entity. An entity has one or more types
(a cup is an `item` one picks up and a `container` one puts things in) and fits a parameter when any
of them does; the first is its primary type, the one shown where a single type is wanted (a listing,
the PDDL object when no other type is more specific there).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from cas.actions import Action

TEXT = "text"
ANY = "any"
OTHER_KIND = "other"  # the palette category of an action whose domain file gives it no kind and no role


def type_chain(tree: dict[str, str | None], type_name: str) -> list[str]:
    """`type_name` and its parents in a type tree (type -> parent), up to the root or a repeat."""
    chain: list[str] = []
    current: str | None = type_name
    while current is not None and current not in chain:
        chain.append(current)
        current = tree.get(current)
    return chain


@dataclass(frozen=True)
class Entity:
    name: str
    types: tuple[str, ...]  # the primary type first
    aliases: tuple[str, ...] = ()
    plurals: tuple[str, ...] = ()  # the domain file's own plural(s) of the name, where the rules fall short
    # where it is found: the place the robot goes to before acting on it (cas.pipeline.arrival); a
    # domain with PDDL says it in its initial state, which this key overrides where given
    location: str | None = None

    @property
    def type(self) -> str:
        """The primary type (the group the domain file lists the entity under)."""
        return self.types[0]


@dataclass(frozen=True)
class Parameter:
    name: str
    types: tuple[str, ...]
    optional: bool = False

    @property
    def is_text(self) -> bool:
        return TEXT in self.types


@dataclass(frozen=True)
class ActionSchema:
    name: str
    description: str
    params: tuple[Parameter, ...] = ()
    keywords: tuple[str, ...] = ()
    extraneous: bool = False
    role: str | None = None  # e.g. "navigation": brings the robot to its first argument (EUP reduction)
    kind: str | None = None  # presentational: the editor's palette category (`moving`, `talking`...)

    @property
    def palette_kind(self) -> str:
        """The palette category: the action's `kind`, else its `role`, else OTHER_KIND."""
        return self.kind or self.role or OTHER_KIND

    @property
    def min_arity(self) -> int:
        return sum(1 for p in self.params if not p.optional)

    def signature(self) -> str:
        """Predicate form used in prompts: `place(object, destination)`."""
        return f"{self.name}({', '.join(p.name for p in self.params)})"


@dataclass(frozen=True)
class Example:
    """A worked example (command and its human-like program), for few-shot prompts and tests."""

    command: str
    actions: tuple  # tuple[cas.actions.Action, ...]


@dataclass(frozen=True)
class Inadmissible:
    """Why a step is not admissible: `kind` is unknown_action, arity, empty_text, unknown_entity or
    wrong_type; `param` and `value` say which argument, where one is at fault."""

    kind: str
    action: str
    param: Parameter | None = None
    value: str = ""


@dataclass
class Domain:
    name: str
    description: str
    types: dict[str, str | None]  # type -> parent type (None for a root)
    entities: dict[str, Entity]
    actions: dict[str, ActionSchema]
    examples: tuple[Example, ...] = ()
    pddl: dict = field(default_factory=dict)  # PDDL semantics, filled by the evaluation layer
    # Further instances of an entity (`plate_2`: a second plate). Programs and initial states may name
    # them and the simulator keeps them apart, but prompts and grammars list only `entities`.
    instances: dict[str, Entity] = field(default_factory=dict)
    # What `--model default` means in this domain: a model spec with its pipeline options (for example a
    # LoRA adapter fine-tuned on this domain's data and the example pool it edits). None: the global default.
    default_model: str | None = None
    # How the pretrained prompt asks for a plan: "key_steps" (the few a person writes) or "every_step"
    # (each step, as a planner writes them); and how many steps a plan may have (the grammar's limit).
    plan_style: str | None = None  # key_steps | every_step; None: not said (the prompt asks for key steps)
    max_steps: int = 8
    # How the editor says things in plain words (optional `phrases` of the file): `types` (type ->
    # "something the robot can pick up"), `facts` (PDDL predicate -> "the robot is at {1}"), `entities`
    # (entity -> words). What is missing is derived from the names (`cas.web.wording`).
    phrases: dict[str, dict[str, str]] = field(default_factory=dict)
    # The order of the palette's action kinds (the domain file's `kinds:`); kinds not in it follow.
    kinds: tuple[str, ...] = ()
    source: Path | None = None
    _derived: dict = field(default_factory=dict, init=False, repr=False, compare=False)  # a copy (dataclasses.replace) builds its own

    def derived(self, key, build, valid=None):
        """What is built from this domain once and reused (resolver, keyword index, grammars...).

        `valid(value)`, when given, says whether a stored value still fits (e.g. an index keyed by the
        id of a pool that may have been freed and its id reused); a stale one is rebuilt."""
        if key not in self._derived or (valid is not None and not valid(self._derived[key])):
            self._derived[key] = build()
        return self._derived[key]

    # --- types ---------------------------------------------------------------------------
    def ancestors(self, type_name: str) -> list[str]:
        """The type itself and every parent up to the root."""
        return type_chain(self.types, type_name)

    def entity(self, name: str) -> Entity | None:
        """An entity or a further instance of one (`plate_2`), or None."""
        return self.entities.get(name) or self.instances.get(name)

    def type_closure(self, entity: Entity) -> list[str]:
        """Every type an entity has: each of its types and their ancestors, without repeats."""
        return list(dict.fromkeys(t for own in entity.types for t in self.ancestors(own)))

    def is_a(self, entity: str, type_name: str) -> bool:
        if type_name == ANY:
            return self.entity(entity) is not None
        ent = self.entity(entity)
        return ent is not None and any(type_name in self.ancestors(t) for t in ent.types)

    def share_type(self, a: str, b: str) -> bool:
        """Whether two entities have a type in common (their own types, not only a shared root)."""
        ea, eb = self.entity(a), self.entity(b)
        return ea is not None and eb is not None and bool(set(ea.types) & set(eb.types))

    def alike(self, a: str, b: str) -> bool:
        """Whether two entities are things of one kind for coordination: they share a type, or they
        fit the very same parameters of the domain's actions ("pick up" and "serve" take a dish or a
        drink: "the pasta and a glass of wine" are coordinated things though the file gives them no
        common type). A thing and a piece of furniture that only a parameter of "anything" takes
        alike ("the cabinet and the duck") fit other parameters apart, so they are not alike."""
        if self.share_type(a, b):
            return True
        if self.entity(a) is None or self.entity(b) is None:
            return False
        roles_a, roles_b = self._roles(a), self._roles(b)
        return bool(roles_a) and roles_a == roles_b

    def _roles(self, name: str) -> frozenset[tuple[str, int]]:
        """The (action, parameter index) pairs an entity may fill, cached per entity."""
        cache = self.derived("roles-of", dict)
        if name not in cache:
            cache[name] = frozenset((schema.name, i) for schema in self.actions.values()
                                    for i, p in enumerate(schema.params) if not p.is_text and self.fits(name, p))
        return cache[name]

    def fits(self, value: str, param: Parameter) -> bool:
        """Whether `value` may fill `param`: any non-empty text for text, else an entity of a fitting type."""
        if param.is_text:
            return bool(value.strip())
        return any(self.is_a(value, t) for t in param.types)

    def candidates(self, param: Parameter) -> list[str]:
        """Every entity that fits a (non-text) parameter, in domain order; built once per set of types
        (the grammar of every edit asks it of every parameter: a fifth of a cached command's time)."""
        key = ("candidates", tuple(param.types), param.is_text)
        return list(self.derived(key, lambda: tuple(name for name in self.entities if self.fits(name, param))))

    # --- lookups -------------------------------------------------------------------------
    def action(self, name: str) -> ActionSchema | None:
        return self.actions.get(name)

    def admissibility(self, action) -> Inadmissible | None:
        """Why `action` is not admissible in this domain, as data (for messages in other words), or None."""
        schema = self.actions.get(action.name)
        if schema is None:
            return Inadmissible("unknown_action", action.name)
        if not schema.min_arity <= len(action.args) <= len(schema.params):
            return Inadmissible("arity", action.name)
        for value, param in zip(action.args, schema.params):
            if not self.fits(value, param):
                if param.is_text:
                    return Inadmissible("empty_text", action.name, param)
                if self.entity(value) is None:
                    return Inadmissible("unknown_entity", action.name, param, value)
                return Inadmissible("wrong_type", action.name, param, value)
        return None

    def check(self, action) -> str | None:
        """Why `action` is not admissible in this domain, or None when it is."""
        problem = self.admissibility(action)
        if problem is None:
            return None
        schema = self.actions.get(action.name)
        if schema is None:
            return f"unknown action '{action.name}'"
        if problem.kind == "arity":
            want = (
                str(len(schema.params))
                if schema.min_arity == len(schema.params)
                else f"{schema.min_arity}-{len(schema.params)}"
            )
            return f"{schema.name} takes {want} argument(s), got {len(action.args)}"
        assert problem.param is not None
        if problem.kind == "empty_text":
            return f"{schema.name}: empty {problem.param.name}"
        if problem.kind == "unknown_entity":
            return f"unknown entity '{problem.value}'"
        return f"{schema.name}: '{problem.value}' is not a {' or '.join(problem.param.types)}"

    def palette_kinds(self) -> list[str]:
        """The kinds the actions have, in palette order: those `kinds` lists first, the rest in the order
        the actions have them."""
        used = dict.fromkeys(a.palette_kind for a in self.actions.values())
        return [k for k in self.kinds if k in used] + [k for k in used if k not in self.kinds]

    def summary(self) -> dict:
        return {
            "name": self.name,
            "description": self.description,
            "entities": len(self.entities),
            "actions": len(self.actions),
            "types": len(self.types),
        }


TEXT_PLACEHOLDER = "…"


def erase_text(domain: Domain, action: Action) -> Action:
    """The action with its free-text arguments replaced by one placeholder: `say("hi")` and
    `say("hello")` are the same action for the measures (two people never say the same words)."""
    schema = domain.actions.get(action.name)
    if schema is None or not any(p.is_text for p in schema.params):
        return action
    args = tuple(TEXT_PLACEHOLDER if i < len(schema.params) and schema.params[i].is_text else a
                 for i, a in enumerate(action.args))
    return Action(action.name, args)
