"""`cas domain`: check a domain file (its YAML and its PDDL) and show what it defines.

Why the PDDL too: a PDDL file that does not parse, or disagrees with the entities and actions, would
otherwise surface only in the first `cas score` or editor check; here it is found when the file is
written. `--schema` prints the JSON Schema of the format (generated from the loader's own spec).
"""

from __future__ import annotations

import sys
import textwrap
from typing import Annotated

import typer

from cas.cli.common import DOMAIN_HELP, JsonFlag, command, print_json


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""
    command(app, "domain", domain_info)


def domain_info(
    domain: Annotated[str, typer.Argument(help=DOMAIN_HELP)] = "home",
    as_json: JsonFlag = False,
    schema: Annotated[bool, typer.Option("--schema", help="Print the JSON Schema of domain files and exit.")] = False,
) -> None:
    """Check a domain file (YAML and PDDL, every problem with its line) and show its types, actions and entities.

    --json: {name, description, types: {type: parent}, actions: [{name, signature, description, params:
    [{name, types, optional}], keywords, extraneous, role, kind}], entities: {name: {types, aliases}}, pddl}.
    """
    from cas.domain.load import load_domain
    from cas.domain.pddl import semantics
    from cas.domain.schema import json_schema_text

    if schema:
        sys.stdout.write(json_schema_text())
        return
    d = load_domain(domain)
    has_pddl = bool(d.pddl and ("domain" in d.pddl or "text" in d.pddl))
    if has_pddl:
        semantics(d)  # parses and cross-checks the PDDL; a DomainError lists what is wrong
    if as_json:
        print_json({
            **d.summary(),
            "types": d.types,
            "actions": [{"name": a.name, "signature": a.signature(), "description": a.description,
                         "params": [{"name": p.name, "types": list(p.types), "optional": p.optional} for p in a.params],
                         "keywords": list(a.keywords), "extraneous": a.extraneous, "role": a.role,
                         "kind": a.palette_kind}
                        for a in d.actions.values()],
            "entities": {e.name: {"types": list(e.types), "aliases": list(e.aliases),
                                  **({"location": e.location} if e.location else {})} for e in d.entities.values()},
            "pddl": "checked" if has_pddl else None,
            "arrival": _arrival(d),
        })
        return
    pddl = f"; PDDL {d.pddl.get('domain', 'inline')} checked" if has_pddl else "; no PDDL semantics"
    typer.echo(f"{d.name}: {len(d.entities)} entities, {len(d.actions)} actions, {len(d.types)} types{pddl}")
    typer.echo("types: " + ", ".join(t if p is None else f"{t} < {p}" for t, p in d.types.items()))
    typer.echo("actions:")
    rows = []
    for a in d.actions.values():
        params = ", ".join(f"{p.name}{'?' if p.optional else ''}: {'|'.join(p.types)}" for p in a.params)
        rows.append((f"{a.name}({params})" + (" [extraneous]" if a.extraneous else ""), a.description))
    width = min(60, max(len(sig) for sig, _ in rows))
    for sig, description in rows:
        typer.echo(f"  {sig:<{width}}  {description}".rstrip())
    typer.echo("entities (by type; an entity of several types under each):")
    by_type: dict[str, list[str]] = {}
    for e in d.entities.values():
        for t in e.types:
            by_type.setdefault(t, []).append(e.name)
    for t, names in by_type.items():
        typer.echo(textwrap.fill(", ".join(names), width=110, initial_indent=f"  {t} ({len(names)}): ",
                                 subsequent_indent="    "))
    way = _arrival(d)
    if way is not None:
        _echo_arrival(way)


def _arrival(d) -> dict | None:
    """What `+arrive` reads from the file (cas.pipeline.arrival) with whom it looks for people with
    (cas.pipeline.search), where `+arrive` is on by default; else None."""
    from cas.pipeline.arrival import arrival_summary, arrives_by_default
    from cas.pipeline.search import search_action

    way = arrival_summary(d) if arrives_by_default(d) else None
    if way is not None:
        search = search_action(d)
        way["search"] = search.name if search is not None else None
    return way


def _echo_arrival(way: dict) -> None:
    """The lines of `cas domain` that say what `+arrive` reads, in a file where it is on by default."""
    if not way["writes_way"]:
        typer.echo(f"the way to places (+arrive): none (no worked example uses {way['navigation']})")
        return
    steps = "before steps at a place" + (f" (not {', '.join(way['without'])})" if way["without"] else "") \
        if way["before_steps"] else "to the places a command names" + (
            ", and to where a thing is to fetch it (no worked example goes to a place right before a step there)"
            if way["fetches_only"] else " only (no worked example goes to a place right before a step there)")
    carried = f" (also before {', '.join(way['carried'])} where nothing took them)" if way["carried"] else ""
    typer.echo(f"the way to places (+arrive): {way['navigation']}, {steps}"
               + (f"; things fetched with {way['fetch']}{carried}" if way["fetch"] and (way["before_steps"] or way["fetches_only"]) else "")
               + (f"; people looked for with {way['search']}" if way["search"] else ""))
    for name, place in way["sited"].items() if way["before_steps"] else ():
        typer.echo(f"  {name}() is done at {place}")
    by_place: dict[str, list[str]] = {}
    for name, place in way["locations"].items():
        by_place.setdefault(place, []).append(name)
    for place, names in by_place.items():
        typer.echo(textwrap.fill(", ".join(names), width=110, initial_indent=f"  found at {place}: ",
                                 subsequent_indent="    "))
    for name, place in way["unused_locations"].items():
        typer.echo(f"  warning: the location of {name} ({place}) is not a place {way['navigation']} takes; it is not gone to")
