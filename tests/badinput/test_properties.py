"""Property-based tests (Hypothesis) of the parsers a user's or a model's text goes through: whatever
the text, they answer or raise a CasError (never another exception), and what they format they read
back unchanged.

- `cas.actions`: the canonical action text (`cas score`, the API, saved programs);
- `cas.pipeline.parse`: the lenient reader of model output;
- `cas.pipeline.pipeline.clean_command`, `cas.pipeline.candidates.clauses`, `cas.pipeline.resolve`:
  a command's normalising, clause splitting and entity resolution;
- `cas.llm.registry`: model specs and their `+KEY=VALUE` options;
- `cas.domain.load`: domain files with any value where a good file has one.
"""

from __future__ import annotations

import pytest

hypothesis = pytest.importorskip("hypothesis", reason="the property tests need hypothesis: pip install -e '.[dev]'")

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from cas.actions import Action, format_sequence, parse_sequence  # noqa: E402
from cas.errors import CasError  # noqa: E402
from cas.pipeline.parse import parse_output  # noqa: E402

# Few examples a test: the machines are small and shared; the properties are cheap to state, and a
# failing example is kept in the Hypothesis database only when the caller asks for one.
FAST = settings(max_examples=150, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])

identifier = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,15}", fullmatch=True)
# anything a user can type or paste: every plane, controls, surrogate-free (str cannot hold lone surrogates from a file)
any_text = st.text(st.characters(exclude_categories=("Cs",)), max_size=200)
# text with the characters the grammars care about, so that near misses are common
action_like = st.lists(st.sampled_from(list("grab(soda), say(\"hi\\\") \n\t;[]<>{}'x_1") + ["move_to", "grab", "\\\"", '"\\x"', "\\u12", '\\"', "\\n"]),
                       max_size=40).map("".join)
actions = st.lists(st.builds(Action, identifier, st.lists(any_text, max_size=4).map(tuple)), max_size=6)


@FAST
@given(st.one_of(any_text, action_like))
def test_action_text_is_read_or_refused_with_a_cas_error(text):
    try:
        parsed = parse_sequence(text)
    except CasError:
        return
    assert all(isinstance(a, Action) for a in parsed)
    assert parse_sequence(format_sequence(parsed)) == parsed  # what it read, formatted, reads back the same


@FAST
@given(actions, st.sampled_from(["\n", " ", ", ", "; "]))
def test_formatted_actions_read_back_unchanged(program, sep):
    assert parse_sequence(format_sequence(program, sep=sep)) == program


def test_an_argument_that_ends_in_a_line_break_is_quoted():
    """Found by the property above: a name-like argument with a trailing line break was written bare
    (a regex `$` matches before a final newline) and read back without it."""
    program = [Action("A", ("A\n",))]
    assert format_sequence(program) == 'A("A\\n")'
    assert parse_sequence(format_sequence(program)) == program


@FAST
@given(actions)
def test_action_dicts_round_trip(program):
    assert [Action.from_dict(a.to_dict()) for a in program] == program


@FAST
@given(st.one_of(any_text, action_like, st.lists(any_text).map("\n".join)))
def test_model_output_parser_never_raises(text):
    out = parse_output(text)
    assert all(isinstance(a.verb, str) and all(isinstance(x, str) for x in a.args) for a in out.actions)
    assert all(isinstance(u, str) for u in out.unparsed)


@FAST
@given(st.lists(st.builds(Action, identifier, st.lists(identifier, max_size=3).map(tuple)), min_size=1, max_size=6))
def test_model_output_in_the_canonical_form_reads_back(program):
    """A model that answers in the canonical form is read exactly (entity arguments)."""
    out = parse_output(format_sequence(program))
    assert [(a.verb, a.args) for a in out.actions] == [(a.name, a.args) for a in program] and not out.unparsed


@FAST
@given(any_text)
def test_commands_are_normalised_or_refused(text):
    from cas.pipeline.pipeline import MAX_COMMAND_CHARS, clean_command

    try:
        cleaned = clean_command(text)
    except CasError:
        return
    assert cleaned and cleaned == cleaned.strip() and "  " not in cleaned and len(cleaned) <= MAX_COMMAND_CHARS
    assert clean_command(cleaned) == cleaned  # normalising twice changes nothing


@FAST
@given(any_text)
def test_clause_splitting_and_entity_resolution_never_crash(text):
    from cas.domain.load import load_domain
    from cas.pipeline.candidates import clauses, keyword_candidate
    from cas.pipeline.resolve import resolver_for

    domain = load_domain("home")
    parts = clauses(text)
    assert all(p and p == p.strip() for p in parts)
    resolver = resolver_for(domain)
    for mention in resolver.mentions(text):
        assert mention.entity in domain.entities
    found = resolver.resolve(text)
    assert found is None or found in domain.entities
    for action in keyword_candidate(domain, text).actions:
        assert action.name in domain.actions


spec_base = st.one_of(st.sampled_from(["default", "smollm2", "gemma3-270m", "openai:m", "anthropic:m", "gguf:x.gguf"]),
                      st.text(st.characters(exclude_categories=("Cs",), exclude_characters="+"), max_size=30))
option_value = st.text(st.characters(exclude_categories=("Cs",), exclude_characters="+"), min_size=1, max_size=20)


@FAST
@given(spec_base, st.dictionaries(st.sampled_from(["adapter", "mode", "shots", "examples", "grammar", "entities"]),
                                  option_value, max_size=4))
def test_model_specs_round_trip(base, options):
    from cas.llm.registry import spec_options

    spec = base + "".join(f"+{k}={v}" for k, v in options.items())
    assert spec_options(spec) == (base, options)


@FAST
@given(st.one_of(any_text, st.builds(lambda b, o: b + "+" + o, spec_base, any_text)))
def test_model_spec_parsing_never_raises_anything_but_a_cas_error(spec):
    from cas.llm.registry import spec_options

    try:
        base, options = spec_options(spec)
    except CasError:
        return
    assert "+" not in base and all(v and "+" not in v for v in options.values())


@FAST
@given(st.one_of(any_text, st.builds(lambda p, r: p + r, st.sampled_from(["openai:", "anthropic:", "gguf:", "scripted:", "x:"]),
                                     any_text)))
def test_building_a_backend_from_any_spec_is_a_backend_or_a_cas_error(spec):
    """`get_llm` on any text: a backend object (models load lazily) or a one-line CasError; never
    another exception. `hf:` is left out: it imports torch, which is slow, not different."""
    from cas.llm.registry import get_llm

    if spec.strip().lower().startswith("hf:") or "/dev/" in spec:
        return
    try:
        llm = get_llm(spec, use_cache=False)
    except CasError as exc:
        assert str(exc).strip()
        return
    assert hasattr(llm, "complete")


# --- domain files -----------------------------------------------------------------------------------------
# Any YAML value where a good domain file has one: the loader answers with a Domain or a DomainError naming
# the place, never another exception. (The wording of those messages is the domain loader's.)
yaml_value = st.recursive(st.one_of(st.none(), st.booleans(), st.integers(), st.floats(allow_nan=False), any_text),
                          lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                  st.dictionaries(st.one_of(any_text, st.integers()), inner, max_size=3)),
                          max_leaves=8)


# a small domain with every section, so that each example parses in milliseconds (home's PDDL takes seconds)
SMALL_DOMAIN = {
    "name": "small", "description": "a few of everything",
    "types": {"location": None, "room": "location", "item": None},
    "entities": {"room": ["kitchen", {"name": "bedroom", "aliases": ["my room"]}], "item": ["soda", "cup"]},
    "actions": {"move_to": {"description": "go", "params": [{"name": "where", "types": ["location"]}], "keywords": ["go"]},
                "grab": {"params": [{"name": "what", "types": ["item"]}], "keywords": ["take", "pick up"]},
                "say": {"params": [{"name": "words", "types": ["text"]}]}},
    "examples": [{"command": "Bring me a soda", "actions": ["move_to(kitchen)", "grab(soda)"]}],
}


def _replace_at(data, path: list[int], value):
    """`data` with the subtree that `path` picks (child index by child index, wrapping) replaced by `value`."""
    if not path or not isinstance(data, (dict, list)) or not data:
        return value
    keys = list(data) if isinstance(data, dict) else list(range(len(data)))
    key = keys[path[0] % len(keys)]
    copy = dict(data) if isinstance(data, dict) else list(data)
    copy[key] = _replace_at(data[key], path[1:], value)
    return copy


@settings(FAST)
@given(st.lists(st.integers(min_value=0, max_value=200), min_size=1, max_size=5), yaml_value)
def test_domain_files_load_or_raise_a_cas_error(path, value):
    import yaml

    from cas.domain.load import parse_domain

    assert parse_domain(yaml.safe_dump(SMALL_DOMAIN)).name == "small"  # the unmutated file is a good one
    text = yaml.safe_dump(_replace_at(SMALL_DOMAIN, path, value), allow_unicode=True)
    try:
        domain = parse_domain(text)
    except CasError:
        return
    assert domain.actions and domain.entities
