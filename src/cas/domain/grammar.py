"""Grammars derived from a domain, so that constrained output is admissible by construction.

`sequence_grammar` is a GBNF grammar (llama.cpp, vLLM) of 1..max_steps lines `name(args)`, each
argument drawn from the entities that fit its parameter's types (free text quoted for `text`), ended
by a blank line: without a terminator, a model fills every optional line (see docs/architecture.md).
`entity_list_grammar` constrains entity inference to a comma-separated list of known entities.
"""

from __future__ import annotations

import json
import re

from cas.domain.model import Domain, Parameter

TEXT_RULE = 'text ::= "\\"" [^"\\\\\\n]{1,80} "\\""'


def _literal(value: str) -> str:
    return json.dumps(value)


def _rule_name(raw: str) -> str:
    return re.sub(r"[^a-z0-9]+", "-", raw.lower()).strip("-") or "x"


def sequence_grammar(domain: Domain, entities: list[str] | None = None, max_steps: int = 8,
                     strict: bool = False, text_words: list[str] | None = None) -> str:
    """GBNF for an action sequence.

    With `entities`, each argument is limited to those of them that fit. A parameter that none of
    them fits falls back to every fitting entity of the domain, unless `strict`: then the actions
    that cannot be written with these entities are left out (a tiny model otherwise fills the gap
    with whatever entity comes first). With `text_words`, free text (what `say` says) is made of
    those words only, normally the command's own: people write `say("phone call")`, and a small model
    otherwise copies the speech of the examples.
    """
    preferred = set(entities or [])
    rules, alternatives = _action_rules(domain, preferred, strict=strict and bool(preferred))
    if not alternatives:  # nothing writable with these entities alone: fall back to the loose grammar
        rules, alternatives = _action_rules(domain, preferred, strict=False)
    head = [
        f'root ::= (step "\\n"){{1,{max_steps}}} "\\n"',
        "step ::= " + " | ".join(alternatives),
        _text_rule(text_words),
    ]
    return "\n".join(head + [f"{k} ::= {v}" for k, v in rules.items()]) + "\n"


def _action_rules(domain: Domain, preferred: set[str], strict: bool) -> tuple[dict[str, str], list[str]]:
    """The rules of every writable, non-extraneous action and of the entity sets they use."""
    rules: dict[str, str] = {}
    alternatives: list[str] = []
    for schema in domain.actions.values():
        if schema.extraneous:  # post-processing would remove it anyway
            continue
        body = _action_body(domain, schema, preferred, rules, strict)
        if body is not None:
            name = f"act-{_rule_name(schema.name)}"
            rules[name] = body
            alternatives.append(name)
    return rules, alternatives


def _action_body(domain: Domain, schema, preferred: set[str], rules: dict[str, str], strict: bool) -> str | None:
    """`"name(" arg ", " arg ")"`, or None when a required argument has no entity to take."""
    parts = []
    for i, param in enumerate(schema.params):
        ref = _param_rule(domain, param, preferred, rules, strict)
        if ref is None:
            if param.optional:
                break
            return None
        piece = f"{_literal(', ')} {ref}" if i else ref
        parts.append(f"({piece})?" if param.optional else piece)
    return " ".join([_literal(schema.name + "(")] + parts + [_literal(")")])


def _text_rule(words: list[str] | None) -> str:
    if not words:
        return TEXT_RULE
    unique = list(dict.fromkeys(w for w in words if w and '"' not in w and "\\" not in w))[:200]
    if not unique:
        return TEXT_RULE
    return ('text ::= "\\"" word (" " word){0,11} [.!?]? "\\""\n'
            f"word ::= {' | '.join(_literal(w) for w in unique)}")


def command_words(command: str) -> list[str]:
    """The words a `say` may use when speech is drawn from the command: its own words, as written."""
    return re.findall(r"[\w']+", command)


def _param_rule(domain: Domain, param: Parameter, preferred: set[str], rules: dict[str, str],
                strict: bool = False) -> str | None:
    if param.is_text:
        return "text"
    names = domain.candidates(param)
    narrowed = [n for n in names if n in preferred]
    if strict and not narrowed:
        return None
    names = narrowed or names
    key = f"ent-{_rule_name('-'.join(param.types))}-{'p' if narrowed else 'all'}"
    if key not in rules:
        rules[key] = " | ".join(_literal(n) for n in names) if names else '"none"'
    return key


def entity_list_grammar(domain: Domain, max_entities: int = 6) -> str:
    """GBNF for `a, b, c` over the domain's entity names, ended by a newline."""
    names = " | ".join(_literal(n) for n in domain.entities)
    return (f'root ::= ent (", " ent){{0,{max_entities - 1}}} "\\n"\n'
            f"ent ::= {names}\n")
