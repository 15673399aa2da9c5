"""Write what the pipeline reads from each command alone, for every evaluation and development set, so
two versions of the code can be compared without running a model.

Run: .venv/bin/python tools/readings_digest.py OUT.json            (the readings at this checkout)
     .venv/bin/python tools/readings_digest.py --compare OLD.json NEW.json

For an older commit, run this file from a checkout of it (`PYTHONPATH=OLD/src python
tools/readings_digest.py old.json`): it also takes the older `command_locations(command, ...)`.

Why: the whole VirtualHome validation split takes hours on two cores from an empty response cache. A
change that alters none of the readings a command feeds the model and the repairs (the entities and
mentions, reported speech, where the command says things are, its parts with what each asks for and
where its steps come) leaves every prompt, and so every cached answer and stored row, as it was, for
every repair that reads the command only. The digest
says, per command, which of those readings changed; a command whose readings changed must be
evaluated again (`cas evaluate` on a file of those items). It does not see changes to steps made
from the model's output (the verifiers, coordination, the way to places): those need the evaluation
itself, or a domain where they cannot act (VirtualHome has no speech action and no way to places).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

SETS = [("virtualhome-eup", "validation"), ("virtualhome-eup", "dev"), ("home-reference", None),
        ("virtualhome-home", "validation"), ("examples/datasets/home-dev-commands.jsonl", None)] + \
       [(f"examples/domains/{d}/{f}.jsonl", None) for d in ("restaurant", "hotel", "office", "warehouse", "library", "lab", "tabletop", "ward")
        for f in ("dev", "reference") if not (d == "ward" and f == "reference")]


def readings() -> dict[str, dict]:
    """Per set and command: entities, mentions, reports, where the command says things are, and its parts."""
    import inspect

    from cas.domain.load import load_domain
    from cas.evaluate.runner import load_items
    from cas.pipeline.arrival import command_locations, places
    from cas.pipeline.entities import infer_entities
    from cas.pipeline.parts import asked, command_parts
    from cas.pipeline.reported import reported_speech
    from cas.pipeline.resolve import resolver_for

    root = Path(__file__).resolve().parents[1]
    takes_domain = "domain" in inspect.signature(command_locations).parameters  # since 23 December 2026
    out: dict[str, dict] = {}
    for name, split in SETS:
        dataset = str(root / name) if name.endswith(".jsonl") else name
        for item in load_items(dataset, split):
            domain = load_domain(item.domain or "home")
            for command in item.commands:
                mentions = resolver_for(domain).mentions(command)
                inference = infer_entities(domain, command, None, source="command")
                out[f"{name}|{split or ''}|{item.id}|{command}"] = {
                    "entities": inference.entities, "mentions": [m.entity for m in inference.mentions],
                    "reports": [r.text for r in reported_speech(domain, command, mentions)],
                    "told": command_locations(*([domain] if takes_domain else []), command, mentions, places(domain)),
                    # `rank` since commit c7e7faa (before it, the order of the words)
                    "parts": [[p.text, sorted(asked(domain, p)), getattr(p, "rank", k)]
                              for k, p in enumerate(command_parts(domain, command))]}
    return out


def compare(old: dict[str, dict], new: dict[str, dict]) -> list[str]:
    """One line per command whose readings differ (or that only one digest has)."""
    lines = []
    for key in sorted(set(old) | set(new)):
        a, b = old.get(key), new.get(key)
        if a != b:
            fields = sorted(f for f in {*(a or {}), *(b or {})} if (a or {}).get(f) != (b or {}).get(f))
            lines.append(f"{key}: {', '.join(fields)}")
    return lines


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("paths", nargs="+", help="OUT.json, or OLD.json NEW.json with --compare")
    parser.add_argument("--compare", action="store_true", help="say which commands' readings differ")
    args = parser.parse_args()
    if args.compare:
        old, new = (json.loads(Path(p).read_text(encoding="utf-8")) for p in args.paths[:2])
        lines = compare(old, new)
        print("\n".join(lines + [f"{len(lines)} of {len(set(old) | set(new))} commands read differently"]))
        return
    digest = readings()
    Path(args.paths[0]).write_text(json.dumps(digest, indent=0, sort_keys=True), encoding="utf-8")
    print(f"{len(digest)} commands written to {args.paths[0]}")


if __name__ == "__main__":
    main()
