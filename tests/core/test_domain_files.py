"""Domain files that fit real robots: several types per entity, plural and counted mentions, and a
loader that reports every problem of a file at once with its line (real files, the real CLI)."""

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest
from typer.testing import CliRunner

from cas.actions import Action
from cas.cli import app
from cas.domain.grammar import sequence_grammar
from cas.domain.load import builtin_path, load_domain, parse_domain
from cas.domain.schema import json_schema, json_schema_text
from cas.domain.yamlfile import read_yaml
from cas.errors import DomainError
from cas.pipeline.resolve import EntityResolver
from cas.sim import simulate
from tests.kitchen_domain import KITCHEN, KITCHEN_PDDL
from tests.kitchen_domain import write_kitchen as _write

ROOT = Path(__file__).resolve().parents[2]

def _cas(*args: str) -> subprocess.CompletedProcess:
    """`cas ARGS` as a user runs it: a process of its own."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    return subprocess.run([sys.executable, "-m", "cas", *args], capture_output=True, text=True, env=env, timeout=120)


def _cli(*args: str) -> subprocess.CompletedProcess:
    """`cas ARGS` run in this process (the same app and error handler, without a process start)."""
    result = CliRunner().invoke(app, list(args))
    return subprocess.CompletedProcess(args, result.exit_code, result.stdout, result.stderr)


def _problems(text: str, source: Path | None = None) -> list[str]:
    with pytest.raises(DomainError) as info:
        parse_domain(text, source)
    assert info.value.problems, "a DomainError from the loader lists its problems"
    return list(info.value.problems)


# --- several types ---------------------------------------------------------------------------------
def test_an_entity_of_two_types_fits_both_kinds_of_parameter(tmp_path):
    d = load_domain(_write(tmp_path))
    cup = d.entities["cup"]
    assert cup.types == ("item", "container") and cup.type == "item"  # the group it is listed under is primary
    grab, put_in = d.actions["grab"], d.actions["put_in"]
    assert "cup" in d.candidates(grab.params[0]) and "cup" in d.candidates(put_in.params[1])
    assert "bowl" not in d.candidates(grab.params[0]) and "apple" not in d.candidates(put_in.params[1])
    assert d.check(Action("grab", ("cup",))) is None and d.check(Action("put_in", ("apple", "cup"))) is None
    grammar = sequence_grammar(d)
    rules = dict(line.split(" ::= ", 1) for line in grammar.splitlines() if " ::= " in line)
    container_rule = next(v for k, v in rules.items() if k.startswith("ent-container"))
    item_rule = next(v for k, v in rules.items() if k.startswith("ent-item"))
    assert '"cup"' in container_rule and '"bowl"' in container_rule and '"cup"' in item_rule


def test_an_entity_of_two_types_is_one_pddl_object_usable_as_both(tmp_path):
    d = load_domain(_write(tmp_path))
    result = simulate(d, [Action("grab", ("cup",)), Action("put_on", ("cup", "counter")),
                          Action("grab", ("apple",)), Action("put_in", ("apple", "cup"))])
    assert [s.status for s in result.steps] == ["ok"] * 4
    assert ("in", "apple", "cup") in result.final and ("on", "cup", "counter") in result.final


def test_two_types_the_pddl_cannot_order_are_an_error_with_advice(tmp_path):
    path = _write(tmp_path, pddl=KITCHEN_PDDL.replace("(:types container - item\n          place item", "(:types container place item"))
    out = _cli("domain", str(path))
    assert out.returncode == 2 and out.stderr.count("\n") == 1, out.stderr
    assert "entity 'cup' has types item and container" in out.stderr and "`container - item`" in out.stderr


def test_cas_domain_shows_entity_and_parameter_types(tmp_path):
    out = _cli("domain", str(_write(tmp_path)))
    assert out.returncode == 0, out.stderr
    assert "PDDL kitchen.pddl checked" in out.stdout
    assert "put_in(object: item, container: container)" in out.stdout
    assert re.search(r"item \(4\): apple, knife, cup, cactus_pot", out.stdout)
    assert re.search(r"container \(2\): cup, bowl", out.stdout)
    data = json.loads(_cli("domain", str(_write(tmp_path)), "--json").stdout)
    assert data["entities"]["cup"]["types"] == ["item", "container"]
    assert data["actions"][1]["params"][1] == {"name": "container", "types": ["container"], "optional": False}


def test_the_single_type_form_of_the_shipped_domains_still_loads(home_domain):
    assert home_domain.entities["kitchen"].types == ("room",)
    assert home_domain.is_a("kitchen", "location") and not home_domain.is_a("kitchen", "item")


# --- plural and counted mentions ------------------------------------------------------------------
@pytest.mark.parametrize("phrase, entity", [
    ("two apples", "apple"), ("knives", "knife"), ("the knives", "knife"), ("a couple of cups", "cup"),
    ("3 mugs", "cup"), ("the cooks", "chef"), ("cactus pots", "cactus_pot"), ("bowls", "bowl"), ("Apple", "apple"),
])
def test_plural_irregular_and_counted_names_resolve(tmp_path, phrase, entity):
    resolver = EntityResolver(load_domain(_write(tmp_path)))
    assert resolver.resolve(phrase, fuzzy=False) == entity


def test_plural_mentions_in_a_command_are_found(tmp_path):
    resolver = EntityResolver(load_domain(_write(tmp_path)))
    command = "Put two apples and the knives in the bowls, then hand the cactus pots to the cooks"
    assert [m.entity for m in resolver.mentions(command)] == ["apple", "knife", "bowl", "cactus_pot", "chef"]
    assert [m.text for m in resolver.mentions(command)][:2] == ["apples", "knives"]


def test_an_alias_keeps_its_possessive(home_domain):
    # `my bedroom` is an alias of master_bedroom: it is not the entity `bedroom` with an article.
    assert [m.entity for m in EntityResolver(home_domain).mentions("Tidy up my bedroom")] == ["master_bedroom"]


# --- names that claim two entities -------------------------------------------------------------------
def test_an_alias_given_to_two_entities_names_both_and_their_lines():
    text = KITCHEN.replace("{name: cactus_pot, plural: cactus pots}", "{name: cactus_pot, aliases: [mug]}")
    (problem,) = _problems(text.replace("pddl: kitchen.pddl\n", ""))
    assert problem == "<domain>:9: entities.item[3].aliases[0]: alias 'mug' is given to both 'cup' (line 8) and 'cactus_pot' (line 9)"


def test_an_alias_that_is_another_entitys_name_is_an_error():
    text = KITCHEN.replace("aliases: [cook]", "aliases: [cook, apple]").replace("pddl: kitchen.pddl\n", "")
    (problem,) = _problems(text)
    assert problem == "<domain>:11: entities.person[0].aliases[1]: alias 'apple' of 'chef' is the name of entity 'apple' (line 6)"
    text = KITCHEN.replace("aliases: [cook]", "aliases: [knives]").replace("pddl: kitchen.pddl\n", "")
    assert "is a plural or singular of the name of entity 'knife'" in _problems(text)[0]


def test_an_entity_listed_twice_says_how_to_give_it_two_types():
    text = KITCHEN.replace("container: [bowl]", "container: [bowl, apple]").replace("pddl: kitchen.pddl\n", "")
    (problem,) = _problems(text)
    assert problem.startswith("<domain>:10: entities.container[1]: entity 'apple' is defined twice (first at line 6 under 'item')")
    assert "{name: apple, types: [item, container]}" in problem


# --- duplicate keys, every problem at once ---------------------------------------------------------
def test_duplicate_keys_are_errors_naming_both_lines():
    text = "name: x\nentities:\n  a: [e]\nactions:\n  go: {}\n  stay: {}\n  go: {keywords: [walk]}\nentities: {a: [f]}\n"
    assert _problems(text) == [
        "<domain>:7: actions.go: duplicate key 'go' (first at line 5; YAML would keep only this one)",
        "<domain>:8: entities: duplicate key 'entities' (first at line 2; YAML would keep only this one)",
    ]


def test_merge_keys_may_be_overridden_without_a_duplicate():
    doc = read_yaml("base: &b {x: 1, y: 2}\nother:\n  <<: *b\n  y: 3\n")
    assert doc.data["other"] == {"x": 1, "y": 3} and not doc.duplicates


def test_every_problem_of_a_file_is_reported_at_once_in_line_order(tmp_path):
    text = ("name: x\n"
            "types: {place: null, thing: nowhere}\n"
            "entities:\n"
            "  place: [kitchen, Bad Name]\n"
            "  thing: [{name: cup, aliases: 5}]\n"
            "actions:\n"
            "  go: {params: [{name: to, types: [zz]}], keywords: [walk], colour: red}\n"
            "examples:\n"
            "  - {command: Fly., actions: 'fly(kitchen)'}\n")
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    out = _cas("domain", str(path))
    assert out.returncode == 2
    lines = out.stderr.splitlines()
    assert lines[0] == f"cas: {path}: 6 problems:"
    assert [re.match(rf"  {re.escape(str(path))}:(\d+): ", line).group(1) for line in lines[1:]] == \
        ["2", "4", "5", "7", "7", "9"]
    assert "types.thing: type 'thing' has unknown parent 'nowhere'" in lines[1]
    assert "entities.place[1]: 'Bad Name' must be lower_snake_case" in lines[2]
    assert "entities.thing[0].aliases: must be a list of strings, not a number (5)" in lines[3]
    assert "unknown key 'colour'" in out.stderr and "unknown type 'zz'" in out.stderr
    assert "examples[0].actions: unknown action 'fly'" in lines[6]
    assert "Traceback" not in out.stderr


# --- wrong YAML types: each named by its key -------------------------------------------------------
BASE = {"name": "x", "types": {"room": None}, "entities": {"room": ["kitchen"]},
        "actions": {"go": {"params": [{"name": "to", "types": ["room"]}], "keywords": ["walk"]}}}


@pytest.mark.parametrize("edit, where, message", [
    (lambda d: d["entities"].update(room=5), "entities.room", "must be a list"),
    (lambda d: d["actions"]["go"].update(params=7), "actions.go.params", "must be a list"),
    (lambda d: d["actions"]["go"].update(keywords=3), "actions.go.keywords", "must be a list of strings"),
    (lambda d: d["entities"].update(room=[{"name": "kitchen", "aliases": 5}]), "entities.room[0].aliases", "must be a list of strings"),
    (lambda d: d.update(types=5), "types", "must be a mapping"),
    (lambda d: d.update(examples=5), "examples", "must be a list"),
    (lambda d: d.update(entities=[]), "entities", "must be a mapping"),
    (lambda d: d["actions"]["go"]["params"][0].update(optional="yes"), "actions.go.params[0].optional", "must be true or false"),
    (lambda d: d["actions"]["go"].update(keywords=[True]), "actions.go.keywords[0]", "quote it"),
    (lambda d: d.update(instances={"kitchen": 1}), "instances.kitchen", "at least 2"),
    (lambda d: d.update(pddl=3), "pddl", "must be a string or a mapping"),
    (lambda d: d.update(name=None), "name", "must be a string"),
])
def test_a_value_of_the_wrong_type_is_named_by_its_key(tmp_path, edit, where, message):
    import yaml

    data = json.loads(json.dumps(BASE))
    edit(data)
    path = tmp_path / "d.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    out = _cli("domain", str(path))
    assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr
    assert re.search(rf"{re.escape(str(path))}:\d+: {re.escape(where)}: .*{message}", out.stderr), out.stderr


# --- files that cannot be read ---------------------------------------------------------------------
def test_a_file_that_is_not_utf8_is_one_line(tmp_path):
    path = tmp_path / "latin1.yaml"
    path.write_bytes("name: caf\xe9\n".encode("latin-1"))
    out = _cas("domain", str(path))
    assert (out.returncode, out.stderr) == (2, f"cas: {path}: not UTF-8 text (byte 0xe9 at offset 9)\n")


def test_a_directory_is_one_line(tmp_path):
    out = _cli("domain", str(tmp_path))
    assert (out.returncode, out.stderr) == (2, f"cas: {tmp_path}: is a directory, not a domain file\n")


def test_an_unreadable_file_is_one_line(tmp_path, monkeypatch):
    path = _write(tmp_path)
    if os.geteuid() != 0:
        path.chmod(0)
        with pytest.raises(DomainError, match="^cannot read .*kitchen.yaml: Permission denied$"):
            load_domain(path)
        return
    # root reads every file whatever its mode: make the read itself fail as it would for a user
    real = Path.read_text
    monkeypatch.setattr(Path, "read_text", lambda self, *a, **k: (_ for _ in ()).throw(PermissionError(13, "Permission denied"))
                        if self == path.resolve() else real(self, *a, **k))
    with pytest.raises(DomainError, match="^cannot read .*kitchen.yaml: Permission denied$"):
        load_domain(path)


def test_yaml_that_does_not_parse_names_its_line():
    with pytest.raises(DomainError, match=r"^<domain>:4: not valid YAML: .*"):
        parse_domain("name: x\nentities: {a: [e]}\nactions: [\n")


# --- the PDDL file, checked by `cas domain` ----------------------------------------------------------
def test_a_pddl_file_that_does_not_parse_is_reported_by_cas_domain(tmp_path):
    path = _write(tmp_path, pddl=KITCHEN_PDDL[:-3])  # unbalanced parentheses
    out = _cas("domain", str(path))
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert out.stderr.startswith(f"cas: {tmp_path / 'kitchen.pddl'}: PDDL does not parse") and "line:" in out.stderr


def test_a_pddl_type_error_names_its_line_and_action(tmp_path):
    # `on` takes an item and a place; a container is an item, so `(on ?c ?i)` is ill-typed in put_in
    pddl = KITCHEN_PDDL.replace(":precondition (holding ?i)\n    :effect (and (not (holding ?i)) (in ?i ?c))",
                                ":precondition (and (holding ?i) (on ?c ?i))\n    :effect (and (not (holding ?i)) (in ?i ?c))")
    assert pddl != KITCHEN_PDDL
    out = _cas("domain", str(_write(tmp_path, pddl=pddl)))
    assert out.returncode == 2 and "Traceback" not in out.stderr
    assert out.stderr.startswith(f"cas: {tmp_path / 'kitchen.pddl'}:7: action 'put_in': PDDL does not parse"), out.stderr
    assert "'on(c, i)' is not well-formed" in out.stderr


def test_pddl_that_disagrees_with_the_domain_lists_every_disagreement(tmp_path):
    pddl = KITCHEN_PDDL.replace("(:action put_on", "(:action polish :parameters (?i - item ?p - place) :effect (on ?i ?p))\n  (:action put_on")
    text = KITCHEN.replace("pddl: kitchen.pddl", "pddl: {domain: kitchen.pddl, init: [shiny counter]}")
    out = _cli("domain", str(_write(tmp_path, text, pddl)))
    assert out.returncode == 2
    assert "2 problems in the PDDL semantics" in out.stderr
    assert "unknown predicate 'shiny'" in out.stderr and "PDDL action 'polish' is not an action" in out.stderr


def test_a_missing_pddl_file_is_a_loader_problem_with_its_line(tmp_path):
    path = _write(tmp_path, pddl=None)
    with pytest.raises(DomainError, match=r"kitchen.yaml:18: pddl: PDDL file 'kitchen.pddl' not found"):
        load_domain(path)


# --- the JSON Schema -------------------------------------------------------------------------------
SHIPPED_SCHEMA = ROOT / "src/cas/domain/data/domain.schema.json"


def test_the_shipped_json_schema_is_up_to_date():
    assert SHIPPED_SCHEMA.read_text(encoding="utf-8") == json_schema_text(), \
        "regenerate: python -m cas domain --schema > src/cas/domain/data/domain.schema.json"
    out = _cas("domain", "--schema")
    assert out.returncode == 0 and json.loads(out.stdout) == json_schema()


def _json_schema_errors(schema: dict, value, path="") -> list[str]:
    """A small JSON Schema checker of its own (the keywords the generated schema uses), so that the
    generated schema is tested as JSON Schema and not only through the spec it comes from."""
    if "anyOf" in schema:
        return [] if any(not _json_schema_errors(s, value, path) for s in schema["anyOf"]) else [f"{path}: anyOf"]
    kinds = {"object": dict, "array": list, "string": str, "boolean": bool, "null": type(None)}
    kind = schema.get("type")
    if kind == "integer":
        if not isinstance(value, int) or isinstance(value, bool) or value < schema.get("minimum", value):
            return [f"{path}: integer"]
        return []
    if kind and not isinstance(value, kinds[kind]):
        return [f"{path}: {kind}"]
    errors = []
    if kind == "string":
        if "pattern" in schema and not re.search(schema["pattern"], value):
            errors.append(f"{path}: pattern")
        if "enum" in schema and value not in schema["enum"]:
            errors.append(f"{path}: enum")
    if kind == "array":
        for i, item in enumerate(value):
            errors += _json_schema_errors(schema["items"], item, f"{path}[{i}]")
    if kind == "object":
        errors += [f"{path}: required {k}" for k in schema.get("required", []) if k not in value]
        for k, v in value.items():
            if "pattern" in schema.get("propertyNames", {}) and not re.search(schema["propertyNames"]["pattern"], k):
                errors.append(f"{path}.{k}: name")
            sub = schema.get("properties", {}).get(k, schema.get("additionalProperties", True))
            errors += [f"{path}.{k}: not allowed"] if sub is False else \
                (_json_schema_errors(sub, v, f"{path}.{k}") if isinstance(sub, dict) else [])
    return errors


@pytest.mark.parametrize("name", ["home", "virtualhome"])
def test_the_json_schema_accepts_the_shipped_domains(name):
    data = read_yaml(builtin_path(name).read_text(encoding="utf-8")).data
    assert _json_schema_errors(json.loads(SHIPPED_SCHEMA.read_text()), data) == []


def test_the_json_schema_rejects_what_the_loader_rejects():
    schema = json.loads(SHIPPED_SCHEMA.read_text())
    for edit in (lambda d: d["entities"].update(room=5), lambda d: d["actions"]["go"].update(keywords=3),
                 lambda d: d.update(colour="red"), lambda d: d["entities"].update(room=[{"name": "kitchen", "aliases": 5}])):
        data = json.loads(json.dumps(BASE))
        edit(data)
        assert _json_schema_errors(schema, data)
    assert _json_schema_errors(schema, BASE) == []
