"""A program in the three forms other tools read: JSON, PDDL plan lines, and an ISL chain automaton.

PDDL and ISL name the domain's actions with the same names and entity parameters in the same order
as the domain file, and drop free-text parameters (PDDL has no strings: `say("hi")` is `(say)`); the
dropped text is kept in a comment so that nothing the user wrote is lost.

ISL (Porfirio et al. 2025): a program imports a PDDL domain, declares labels (here one per distinct
action) and a module whose automaton is a chain, one state per step:

    import pddl.home
    labels
      move_to_kitchen: [ action: move_to, params: [kitchen] ],
      grab_soda: [ action: grab, params: [soda] ]
    endlabels
    module
      st: [0: init, 1: move_to_kitchen, 2: grab_soda];
      [] 0 -> 1;
      [] 1 -> 2;
    endmodule
"""

from __future__ import annotations

import json
import re

from cas.actions import Action
from cas.domain.model import Domain
from cas.errors import BadInputError

FORMATS = {"json": ("application/json", "json"), "pddl": ("text/plain", "pddl"), "isl": ("text/plain", "isl")}
_ID = re.compile(r"[^A-Za-z0-9_]+")


def _one_line(text: str) -> str:
    """Text safe inside a one-line comment (no line breaks or control characters)."""
    return " ".join("".join(ch if ch.isprintable() else " " for ch in str(text)).split())


def _identifier(text: str) -> str:
    ident = _ID.sub("_", str(text)).strip("_") or "x"
    return ident if not ident[0].isdigit() else f"x_{ident}"


def split_args(domain: Domain, action: Action) -> tuple[list[str], list[tuple[str, str]]]:
    """(entity arguments as PDDL names, [(parameter name, text)] of the free-text ones)."""
    schema = domain.action(action.name)
    entities, texts = [], []
    for i, value in enumerate(action.args):
        param = schema.params[i] if schema and i < len(schema.params) else None
        if param is not None and param.is_text:
            texts.append((param.name, value))
        else:
            entities.append(_identifier(value))
    return entities, texts


def to_json(domain: Domain, actions: list[Action], command: str = "", name: str = "") -> str:
    data = {"domain": domain.name, "name": name, "command": command, "actions": [a.to_dict() for a in actions],
            "text": [str(a) for a in actions]}
    return json.dumps(data, ensure_ascii=False, indent=2) + "\n"


def to_pddl(domain: Domain, actions: list[Action], command: str = "") -> str:
    """One `(action arg ...)` line a step, as planners and VAL write plans."""
    lines = [f"; domain: {domain.name}"]
    if command:
        lines.append(f"; command: {_one_line(command)}")
    for action in actions:
        entities, texts = split_args(domain, action)
        line = "(" + " ".join([_identifier(action.name), *entities]) + ")"
        if texts:
            line += "  ; " + ", ".join(f"{p}: {json.dumps(_one_line(t), ensure_ascii=False)}" for p, t in texts)
        lines.append(line)
    return "\n".join(lines) + "\n"


def to_isl(domain: Domain, actions: list[Action], command: str = "") -> str:
    """A chain automaton over the actions, one label per distinct action (text in `#` comments)."""
    labels: dict[tuple, str] = {}
    used: set[str] = set()
    decls, notes = [], []
    states = ["0: init"]
    for step, action in enumerate(actions, start=1):
        entities, texts = split_args(domain, action)
        key = (action.name, tuple(entities), tuple(texts))
        if key not in labels:
            base = _identifier("_".join([action.name, *entities]))
            label, n = base, 2
            while label in used or label in _ISL_RESERVED:
                label, n = f"{base}_{n}", n + 1
            used.add(label)
            labels[key] = label
            decls.append(f"  {label}: [ action: {_identifier(action.name)}, params: [{', '.join(entities)}] ]")
        if texts:
            notes.append(f"# step {step} {action.name}: "
                         + ", ".join(f"{p}: {json.dumps(_one_line(t), ensure_ascii=False)}" for p, t in texts))
        states.append(f"{step}: {labels[key]}")
    out = [f"# {domain.name} program exported by CAS"]
    if command:
        out.append(f"# command: {_one_line(command)}")
    out += notes
    out += ["", f"import pddl.{_identifier(domain.name)}", "", "labels", ",\n".join(decls), "endlabels", "",
            "module", f"  st: [{', '.join(states)}];"]
    out += [f"  [] {i} -> {i + 1};" for i in range(len(actions))]
    out += ["endmodule", "", "options conditional_effects; endoptions"]
    return "\n".join(line for line in out if line is not None) + "\n"


_ISL_RESERVED = {"import", "labels", "not", "action", "predicate", "params", "endlabels", "module", "st", "guard",
                 "init", "endmodule", "options", "conditional_effects", "endoptions"}


def export_program(domain: Domain, actions: list[Action], fmt: str, command: str = "", name: str = "") -> str:
    """The program in `fmt` (json, pddl or isl)."""
    if fmt == "json":
        return to_json(domain, actions, command, name)
    if fmt == "pddl":
        return to_pddl(domain, actions, command)
    if fmt == "isl":
        return to_isl(domain, actions, command)
    raise BadInputError(f"unknown export format '{fmt}': use {', '.join(FORMATS)}")
