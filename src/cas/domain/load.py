"""Read a domain file (YAML) into a `Domain`, with validation that names the offending place.

File format (see docs/domain-format.md):

    name: home
    description: ...
    types: {location: null, room: location, ...}          # type: parent
    entities: {room: [kitchen, {name: fridge_x, aliases: [fridge]}], ...}   # grouped by type
    actions:
      move_to: {description: ..., params: [{name: destination, types: [location]}], keywords: [walk, go]}
    examples: [{command: "...", actions: ["move_to(kitchen)", ...]}]
    pddl: home.pddl                                        # optional, relative to the file
"""

from __future__ import annotations

import re
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import yaml

from cas.actions import parse_sequence
from cas.domain.model import ANY, TEXT, ActionSchema, Domain, Entity, Example, Parameter
from cas.errors import CasError, DomainError

_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
BUILTIN = ("home", "virtualhome")


def builtin_path(name: str) -> Path:
    return Path(str(resources.files("cas.domain") / "data" / f"{name}.yaml"))


def resolve_domain_path(spec: str | Path) -> Path:
    """A built-in name (`home`) or a path to a YAML file."""
    if isinstance(spec, str) and spec in BUILTIN:
        return builtin_path(spec)
    path = Path(spec)
    if not path.exists():
        raise DomainError(f"no domain '{spec}': not a built-in ({', '.join(BUILTIN)}) and no such file")
    return path


@lru_cache(maxsize=16)
def _load_cached(path: str, mtime: float) -> Domain:
    return parse_domain(Path(path).read_text(encoding="utf-8"), source=Path(path))


def load_domain(spec: str | Path = "home") -> Domain:
    """Load a domain by built-in name or path; parsed once per process (and per file version)."""
    path = resolve_domain_path(spec).resolve()
    return _load_cached(str(path), path.stat().st_mtime)


def parse_domain(text: str, source: Path | None = None) -> Domain:
    where = str(source) if source else "<domain>"
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise DomainError(f"{where}: not valid YAML: {exc}") from exc
    if not isinstance(data, dict):
        raise DomainError(f"{where}: a domain file must be a mapping with name, types, entities, actions")
    for key in ("name", "entities", "actions"):
        if key not in data:
            raise DomainError(f"{where}: missing required key '{key}'")

    types = _parse_types(data.get("types") or {}, where)
    entities = _parse_entities(data["entities"], types, where)
    actions = _parse_actions(data["actions"], types, where)
    domain = Domain(
        name=str(data["name"]),
        description=str(data.get("description", "")).strip(),
        types=types,
        entities=entities,
        actions=actions,
        source=source,
    )
    domain.instances = _parse_instances(data.get("instances") or {}, entities, where)
    domain.examples = _parse_examples(data.get("examples") or [], domain, where)
    default_model = data.get("default_model")
    if default_model is not None:
        if not isinstance(default_model, str) or not default_model.strip():
            raise DomainError(f"{where}: default_model must be a model spec (a string such as 'smollm2+mode=edit')")
        domain.default_model = default_model.strip()
    pddl = data.get("pddl")
    if pddl is not None:
        domain.pddl = _parse_pddl(pddl, source, where)
    return domain


def _parse_types(raw: Any, where: str) -> dict[str, str | None]:
    if not isinstance(raw, dict):
        raise DomainError(f"{where}: 'types' must map each type to its parent (or null)")
    types: dict[str, str | None] = {}
    for name, parent in raw.items():
        _check_name(str(name), f"{where}: type", reserved=(TEXT, ANY))
        types[str(name)] = None if parent is None else str(parent)
    for name, parent in types.items():
        if parent is not None and parent not in types:
            raise DomainError(f"{where}: type '{name}' has unknown parent '{parent}'")
        seen: set[str] = set()
        current: str | None = name
        while current is not None:
            if current in seen:
                raise DomainError(f"{where}: type '{name}' is part of a cycle")
            seen.add(current)
            current = types[current]
    return types


def _parse_entities(raw: Any, types: dict, where: str) -> dict[str, Entity]:
    if not isinstance(raw, dict):
        raise DomainError(f"{where}: 'entities' must map each type to a list of entities")
    entities: dict[str, Entity] = {}
    for type_name, items in raw.items():
        type_name = str(type_name)
        if type_name not in types:
            if types:
                raise DomainError(f"{where}: entities listed under unknown type '{type_name}'")
            types[type_name] = None  # a domain without a types section: each group is a root type
        for item in items or []:
            aliases: tuple[str, ...] = ()
            if isinstance(item, str):
                name = item
            elif isinstance(item, dict) and "name" in item:
                name, aliases = str(item["name"]), tuple(str(a) for a in item.get("aliases") or ())
            else:
                raise DomainError(f"{where}: entity under '{type_name}' must be a name or {{name, aliases}}: {item!r}")
            _check_name(name, f"{where}: entity")
            if name in entities:
                raise DomainError(f"{where}: entity '{name}' is defined twice")
            entities[name] = Entity(name=name, type=type_name, aliases=aliases)
    if not entities:
        raise DomainError(f"{where}: a domain needs at least one entity")
    return entities


def _parse_instances(raw: Any, entities: dict[str, Entity], where: str) -> dict[str, Entity]:
    """`instances: {plate: 3}` -> entities `plate_2`, `plate_3` of plate's type (the first is `plate`)."""
    if not isinstance(raw, dict):
        raise DomainError(f"{where}: 'instances' must map an entity to how many instances it has")
    out: dict[str, Entity] = {}
    for name, count in raw.items():
        base = entities.get(str(name))
        if base is None or not isinstance(count, int) or count < 2:
            raise DomainError(f"{where}: instances: '{name}' must be an entity with a count of 2 or more")
        for n in range(2, count + 1):
            inst = f"{base.name}_{n}"
            if inst in entities:
                raise DomainError(f"{where}: instance '{inst}' is also an entity")
            out[inst] = Entity(name=inst, type=base.type)
    return out


def _parse_actions(raw: Any, types: dict, where: str) -> dict[str, ActionSchema]:
    if not isinstance(raw, dict) or not raw:
        raise DomainError(f"{where}: 'actions' must map each action name to its definition")
    actions: dict[str, ActionSchema] = {}
    for name, spec in raw.items():
        name = str(name)
        _check_name(name, f"{where}: action")
        spec = spec or {}
        if not isinstance(spec, dict):
            raise DomainError(f"{where}: action '{name}' must be a mapping")
        params: list[Parameter] = []
        for i, p in enumerate(spec.get("params") or []):
            if not isinstance(p, dict) or "name" not in p:
                raise DomainError(f"{where}: action '{name}' parameter {i + 1} needs a name")
            raw_types = p.get("types", p.get("type", ANY))
            if not isinstance(raw_types, (str, list, tuple)):
                raise DomainError(f"{where}: action '{name}' parameter '{p['name']}': types must be a name or a list")
            ptypes = (raw_types,) if isinstance(raw_types, str) else tuple(str(t) for t in raw_types)
            for t in ptypes:
                if t not in types and t not in (TEXT, ANY):
                    raise DomainError(f"{where}: action '{name}' parameter '{p['name']}' has unknown type '{t}'")
            optional = bool(p.get("optional", False))
            if params and params[-1].optional and not optional:
                raise DomainError(f"{where}: action '{name}': a required parameter follows an optional one")
            params.append(Parameter(name=str(p["name"]), types=ptypes, optional=optional))
        keywords = tuple(str(k).lower() for k in spec.get("keywords") or ())
        actions[name] = ActionSchema(
            name=name,
            description=str(spec.get("description", "")).strip(),
            params=tuple(params),
            keywords=keywords,
            extraneous=bool(spec.get("extraneous", False)),
            role=str(spec["role"]) if spec.get("role") else None,
        )
    return actions


def _parse_examples(raw: Any, domain: Domain, where: str) -> tuple[Example, ...]:
    examples = []
    for i, ex in enumerate(raw):
        if not isinstance(ex, dict) or "command" not in ex or "actions" not in ex:
            raise DomainError(f"{where}: example {i + 1} needs 'command' and 'actions'")
        text = ex["actions"] if isinstance(ex["actions"], str) else " ".join(ex["actions"])
        try:
            actions = tuple(parse_sequence(text))
        except CasError as exc:
            raise DomainError(f"{where}: example {i + 1}: {exc}") from exc
        for action in actions:
            problem = domain.check(action)
            if problem:
                raise DomainError(f"{where}: example {i + 1}: {problem}")
        examples.append(Example(command=str(ex["command"]), actions=actions))
    return tuple(examples)


def _parse_pddl(raw: Any, source: Path | None, where: str) -> dict:
    """`pddl` names a PDDL domain file (relative to the domain file) or holds {domain, init, ...}."""
    if isinstance(raw, str):
        raw = {"domain": raw}
    if not isinstance(raw, dict):
        raise DomainError(f"{where}: 'pddl' must be a file name or a mapping")
    out = dict(raw)
    if "domain" in out and source is not None:
        path = (source.parent / str(out["domain"])).resolve()
        if not path.exists():
            raise DomainError(f"{where}: PDDL file '{out['domain']}' not found next to the domain file")
        out["domain_path"] = path
    return out


def _check_name(name: str, what: str, reserved: tuple[str, ...] = ()) -> None:
    if not _NAME.match(name):
        raise DomainError(f"{what} '{name}' must be lower_snake_case (letters, digits, underscores)")
    if name in reserved:
        raise DomainError(f"{what} '{name}' is reserved")
