"""Read a domain file (YAML) into a `Domain`, reporting every problem at once, each with its line.

File format (see docs/domain-format.md):

    name: home
    description: ...
    types: {location: null, room: location, ...}          # type: parent
    entities: {room: [kitchen, {name: fridge_x, aliases: [fridge]}], ...}   # grouped by (primary) type
    actions:
      move_to: {description: ..., params: [{name: destination, types: [location]}], keywords: [walk, go]}
    examples: [{command: "...", actions: ["move_to(kitchen)", ...]}]
    pddl: home.pddl                                        # optional, relative to the file
    phrases: {types: {item: something the robot can pick up}, facts: {robot_at: the robot is at {1}}}  # optional

How it checks, and why in this order: the YAML is read with the line of every key and item
(`cas.domain.yamlfile`, which also finds duplicate keys that plain YAML would silently merge); its
shape is validated against `cas.domain.schema.DOMAIN`, the spec the shipped JSON Schema is generated
from, so the loader and an editor agree on what a file may say; then what a shape cannot say: types
that exist, no cycle, each entity once, aliases that name one entity and shadow no name, admissible
examples. The builders skip what the shape check already reported, so one run finds every problem;
all go into one DomainError, each as `file:line: key.path: what`.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

from cas.actions import parse_sequence
from cas.domain.model import ANY, TEXT, ActionSchema, Domain, Entity, Example, Parameter, type_chain
from cas.domain.names import inflections, normalize
from cas.domain.schema import PLAN_STYLES, format_path, validate
from cas.domain.yamlfile import YamlDoc, YamlSyntaxError, read_yaml
from cas.errors import CasError, DomainError

BUILTIN = ("home", "virtualhome")
Path_ = tuple[Any, ...]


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


def read_text(path: Path, what: str = "domain file") -> str:
    """A file's UTF-8 text, or a one-line DomainError saying why it cannot be read."""
    try:
        return path.read_text(encoding="utf-8")
    except IsADirectoryError:
        raise DomainError(f"{path}: is a directory, not a {what}") from None
    except UnicodeDecodeError as exc:
        raise DomainError(f"{path}: not UTF-8 text (byte 0x{exc.object[exc.start]:02x} at offset {exc.start})") from None
    except OSError as exc:
        raise DomainError(f"cannot read {path}: {exc.strerror or exc}") from None


@lru_cache(maxsize=16)
def _load_cached(path: str, mtime: float) -> Domain:
    return parse_domain(read_text(Path(path)), source=Path(path))


def load_domain(spec: str | Path = "home") -> Domain:
    """Load a domain by built-in name or path; parsed once per process (and per file version)."""
    path = resolve_domain_path(spec).resolve()
    try:
        mtime = path.stat().st_mtime
    except OSError as exc:
        raise DomainError(f"cannot read {path}: {exc.strerror or exc}") from None
    return _load_cached(str(path), mtime)


class _Report:
    """The problems found in one file, each placed at its line."""

    def __init__(self, where: str, doc: YamlDoc):
        self.where, self.doc = where, doc
        self.items: list[tuple[int, str]] = []

    def line(self, path: Path_) -> int | None:
        return self.doc.line(path)

    def add(self, path: Path_, message: str, line: int | None = None) -> None:
        line = line if line is not None else self.line(path)
        key = format_path(path)
        self.items.append((line or 0, f"{self.where}{f':{line}' if line else ''}: {key + ': ' if key else ''}{message}"))

    def raise_if_any(self) -> None:
        if not self.items:
            return
        problems = tuple(text for _, text in sorted(self.items, key=lambda item: item[0]))
        if len(problems) == 1:
            raise DomainError(problems[0], problems)
        raise DomainError(f"{self.where}: {len(problems)} problems:\n" + "\n".join(f"  {p}" for p in problems), problems)


def parse_domain(text: str, source: Path | None = None) -> Domain:
    """The domain a domain file's text defines; `source`, its path, places messages and the PDDL file."""
    where = str(source) if source else "<domain>"
    try:
        doc = read_yaml(text)
    except YamlSyntaxError as exc:
        raise DomainError(f"{where}{f':{exc.line}' if exc.line else ''}: not valid YAML: {exc}") from exc
    report = _Report(where, doc)
    for path, line, first in doc.duplicates:
        report.add(path, f"duplicate key '{path[-1]}' (first at line {first}; YAML would keep only this one)", line=line)
    data = doc.data
    if not isinstance(data, dict):
        report.add((), "a domain file must be a mapping with name, types, entities, actions")
        report.raise_if_any()
    for path, message in validate(data):
        report.add(path, message)

    types = _parse_types(data.get("types"), report)
    entities, places = _parse_entities(data.get("entities"), types, report)
    _check_names(entities, places, report)
    domain = Domain(
        name=str(data.get("name", "")),
        description=data["description"].strip() if isinstance(data.get("description"), str) else "",
        types=types,
        entities=entities,
        actions=_parse_actions(data.get("actions"), types, report),
        source=source,
    )
    domain.kinds = _parse_kinds(data.get("kinds"), domain.actions, report)
    domain.instances = _parse_instances(data.get("instances"), entities, report)
    domain.examples = _parse_examples(data.get("examples"), domain, report)
    default_model = data.get("default_model")
    if isinstance(default_model, str):
        if not default_model.strip():
            report.add(("default_model",), "must be a model spec (a string such as 'smollm2+mode=edit')")
        domain.default_model = default_model.strip() or None
    if isinstance(data.get("plan_style"), str) and data["plan_style"] in PLAN_STYLES:
        domain.plan_style = data["plan_style"]
    if isinstance(data.get("max_steps"), int) and not isinstance(data["max_steps"], bool) and data["max_steps"] >= 1:
        domain.max_steps = data["max_steps"]
    if isinstance(data.get("name"), str) and not data["name"].strip():
        report.add(("name",), "must not be empty")
    domain.pddl = _parse_pddl(data.get("pddl"), source, report)
    domain.phrases = _parse_phrases(data.get("phrases"), domain, report)
    report.raise_if_any()
    return domain


def _parse_types(raw: Any, report: _Report) -> dict[str, str | None]:
    types: dict[str, str | None] = {}
    if not isinstance(raw, dict):
        return types
    for name, parent in raw.items():
        if not isinstance(name, str):
            continue
        if name in (TEXT, ANY):
            report.add(("types", name), f"type '{name}' is reserved")
        types[name] = parent if isinstance(parent, str) else None
    for name, parent in list(types.items()):
        if parent is not None and parent not in types:
            report.add(("types", name), f"type '{name}' has unknown parent '{parent}'")
            types[name] = None
    in_cycle: set[str] = set()
    for name in types:
        chain = type_chain(types, name)
        top = types[chain[-1]]
        if top is not None and top not in in_cycle:  # the chain ended on a repeat: a cycle
            cycle = chain[chain.index(top):]
            in_cycle.update(cycle)
            report.add(("types", top), f"type '{top}' is part of a cycle ({' -> '.join([*cycle, top])})")
    for name in in_cycle:
        types[name] = None  # so that later lookups terminate; the file is rejected anyway
    return types


def _strings(value: Any) -> tuple[str, ...]:
    if isinstance(value, str):
        return (value,)
    return tuple(v for v in value if isinstance(v, str)) if isinstance(value, list) else ()


def _parse_entities(raw: Any, types: dict[str, str | None], report: _Report) -> tuple[dict[str, Entity], dict[str, Path_]]:
    """The entities, and the path of each in the file (for messages that name two places)."""
    entities: dict[str, Entity] = {}
    places: dict[str, Path_] = {}
    if not isinstance(raw, dict):
        return entities, places
    declared = bool(types)
    for group in raw:
        if isinstance(group, str) and group not in types:
            if declared:
                report.add(("entities", group), f"entities listed under unknown type '{group}'")
            types[group] = None  # without a types section each group is a root type
    for group, items in raw.items():
        if not isinstance(group, str) or not isinstance(items, list):
            continue
        for i, item in enumerate(items):
            path: Path_ = ("entities", group, i)
            aliases: tuple[str, ...]
            extra: tuple[str, ...]
            plurals: tuple[str, ...]
            location: str | None = None
            if isinstance(item, str):
                name, aliases, extra, plurals = item, (), (), ()
            elif isinstance(item, dict) and isinstance(item.get("name"), str):
                name, aliases = item["name"], _strings(item.get("aliases"))
                extra, plurals = _strings(item.get("types")), _strings(item.get("plural"))
                location = item["location"] if isinstance(item.get("location"), str) else None
            else:
                continue  # the shape check said why
            for t in extra:
                if t not in types and t not in (TEXT, ANY):
                    report.add((*path, "types"), f"entity '{name}' has unknown type '{t}'")
            if name in entities:
                first = places[name]
                report.add(path, f"entity '{name}' is defined twice (first at line {report.line(first)} under "
                                 f"'{first[1]}'); for several types write {{name: {name}, types: [{first[1]}, {group}]}}")
                continue
            entities[name] = Entity(name=name, types=tuple(dict.fromkeys((group, *extra))), aliases=aliases, plurals=plurals,
                                    location=location)
            places[name] = path
    if not entities and isinstance(raw, dict):
        report.add(("entities",), "a domain needs at least one entity")
    for name, entity in entities.items():
        if entity.location is not None and (entity.location not in entities or entity.location == name):
            what = "itself" if entity.location == name else f"'{entity.location}', which is not an entity"
            report.add((*places[name], "location"), f"entity '{name}' has location {what}")
    return entities, places


def _check_names(entities: dict[str, Entity], places: dict[str, Path_], report: _Report) -> None:
    """Each word for an entity names that entity only: an alias (or a plural) must not be another entity's
    name, the plural or singular of one, or another entity's alias. The resolver would otherwise pick one
    of the two without a word (names first, then aliases in file order)."""
    names: dict[str, str] = {}
    for name in entities:
        names.setdefault(normalize(name), name)
    name_forms: dict[str, str] = {}
    for form, name in names.items():
        for other in inflections(form):
            name_forms.setdefault(other, name)
    given: dict[str, tuple[str, Path_]] = {}
    for name, entity in entities.items():
        base = places[name]
        words = [(a, (*base, "aliases", j), "alias") for j, a in enumerate(entity.aliases)]
        words += [(p, (*base, "plural") if len(entity.plurals) == 1 else (*base, "plural", j), "plural")
                  for j, p in enumerate(entity.plurals)]
        for word, path, kind in words:
            form = normalize(word, drop_articles=False)
            if not form:
                report.add(path, f"{kind} '{word}' of '{name}' has no words")
                continue
            owner = names.get(form) or name_forms.get(form)
            if owner is not None and owner != name:
                how = "the name" if form in names else "a plural or singular of the name"
                report.add(path, f"{kind} '{word}' of '{name}' is {how} of entity '{owner}' "
                                 f"(line {report.line(places[owner])})")
                continue
            if form in given and given[form][0] != name:
                other, other_path = given[form]
                report.add(path, f"{kind} '{word}' is given to both '{other}' (line {report.line(other_path)}) "
                                 f"and '{name}' (line {report.line(path)})")
                continue
            given.setdefault(form, (name, path))


def _parse_instances(raw: Any, entities: dict[str, Entity], report: _Report) -> dict[str, Entity]:
    """`instances: {plate: 3}` -> entities `plate_2`, `plate_3` of plate's types (the first is `plate`)."""
    out: dict[str, Entity] = {}
    if not isinstance(raw, dict):
        return out
    for name, count in raw.items():
        if not isinstance(name, str) or not isinstance(count, int) or isinstance(count, bool) or count < 2:
            continue
        base = entities.get(name)
        if base is None:
            report.add(("instances", name), f"'{name}' is not an entity")
            continue
        for n in range(2, count + 1):
            inst = f"{base.name}_{n}"
            if inst in entities:
                report.add(("instances", name), f"instance '{inst}' is also an entity")
            out[inst] = Entity(name=inst, types=base.types)
    return out


def _parse_actions(raw: Any, types: dict[str, str | None], report: _Report) -> dict[str, ActionSchema]:
    actions: dict[str, ActionSchema] = {}
    if not isinstance(raw, dict):
        return actions
    if not raw:
        report.add(("actions",), "a domain needs at least one action")
    for name, spec in raw.items():
        if not isinstance(name, str):
            continue
        spec = spec if isinstance(spec, dict) else {}
        params: list[Parameter] = []
        raw_params = spec.get("params")
        for i, p in enumerate(raw_params if isinstance(raw_params, list) else []):
            if not isinstance(p, dict) or not isinstance(p.get("name"), str):
                continue
            path: Path_ = ("actions", name, "params", i)
            key = "types" if "types" in p else "type"
            ptypes = _strings(p.get(key)) if key in p else (ANY,)
            if not ptypes:
                report.add((*path, key), f"parameter '{p['name']}' accepts no type (use `any` for every entity)")
            for t in ptypes:
                if t not in types and t not in (TEXT, ANY):
                    report.add((*path, key), f"parameter '{p['name']}' has unknown type '{t}'")
            optional = p.get("optional") is True
            if params and params[-1].optional and not optional:
                report.add(path, "a required parameter follows an optional one")
            if any(q.name == p["name"] for q in params):
                report.add(path, f"parameter '{p['name']}' appears twice")
            params.append(Parameter(name=p["name"], types=ptypes, optional=optional))
        description = spec.get("description")
        role, kind = spec.get("role"), spec.get("kind")
        actions[name] = ActionSchema(
            name=name,
            description=description.strip() if isinstance(description, str) else "",
            params=tuple(params),
            keywords=tuple(k.lower() for k in _strings(spec.get("keywords"))),
            extraneous=spec.get("extraneous") is True,
            role=role if isinstance(role, str) and role else None,
            kind=kind if isinstance(kind, str) and kind else None,
        )
    return actions


def _parse_kinds(raw: Any, actions: dict[str, ActionSchema], report: _Report) -> tuple[str, ...]:
    """`kinds: [moving, handling]`: the palette's order of the actions' kinds. A listed kind that no action
    has is an error (a misspelling would otherwise be ignored), and so is one listed twice."""
    used = {a.palette_kind for a in actions.values()}
    out: list[str] = []
    for i, kind in enumerate(raw if isinstance(raw, list) else []):
        if not isinstance(kind, str):
            continue
        if kind in out:
            report.add(("kinds", i), f"kind '{kind}' is listed twice")
        elif kind not in used:
            report.add(("kinds", i), f"no action has kind '{kind}' (kinds of the actions: {', '.join(sorted(used))})")
        else:
            out.append(kind)
    return tuple(out)


def _parse_examples(raw: Any, domain: Domain, report: _Report) -> tuple[Example, ...]:
    examples = []
    for i, ex in enumerate(raw if isinstance(raw, list) else []):
        if not isinstance(ex, dict) or not isinstance(ex.get("command"), str):
            continue
        program = ex.get("actions")
        if not isinstance(program, (str, list)):
            continue
        path: Path_ = ("examples", i, "actions")
        text = program if isinstance(program, str) else " ".join(_strings(program))
        try:
            actions = tuple(parse_sequence(text))
        except CasError as exc:
            report.add(path, str(exc))
            continue
        problems = [p for p in (domain.check(a) for a in actions) if p]
        for problem in problems:
            report.add(path, problem)
        if not problems:
            examples.append(Example(command=ex["command"], actions=actions))
    return tuple(examples)


def _parse_phrases(raw: Any, domain: Domain, report: _Report) -> dict[str, dict[str, str]]:
    """`phrases`: types and entities that exist (fact phrases are checked against the PDDL's predicates
    where the PDDL is read, `cas.domain.pddl`)."""
    if not isinstance(raw, dict):
        return {}
    known: dict[str, dict[str, Any]] = {"types": dict(domain.types), "entities": dict(domain.entities)}
    out: dict[str, dict[str, str]] = {}
    for group, table in raw.items():
        if not isinstance(table, dict):
            continue
        for key, text in table.items():
            if group in known and key not in known[group]:
                what = "type" if group == "types" else "entity"
                report.add(("phrases", group, key), f"no {what} '{key}' in the domain")
            elif isinstance(text, str) and text.strip():
                out.setdefault(group, {})[str(key)] = text.strip()
    return out


def _parse_pddl(raw: Any, source: Path | None, report: _Report) -> dict:
    """`pddl` names a PDDL domain file (relative to the domain file) or holds {domain, init, ...}."""
    path: Path_ = ("pddl",) if isinstance(raw, str) else ("pddl", "domain")
    if isinstance(raw, str):
        raw = {"domain": raw}
    if not isinstance(raw, dict):
        return {}
    out = dict(raw)
    if isinstance(out.get("domain"), str) and source is not None:
        file = (source.parent / out["domain"]).resolve()
        if not file.is_file():
            report.add(path, f"PDDL file '{out['domain']}' not found next to the domain file")
        else:
            out["domain_path"] = file
    return out
