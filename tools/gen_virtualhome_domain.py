#!/usr/bin/env python3
"""Generate `src/cas/domain/data/virtualhome.yaml` from the vendored VirtualHome archives.

Why a script: the domain must list exactly the actions, arities and objects the data uses, and a
hand-typed list of 76 actions and 310 objects would drift from the archives. Run it again whenever the
archives change; the output is deterministic (sorted, no timestamps).

    .venv/bin/python tools/gen_virtualhome_domain.py          # writes the file
    .venv/bin/python tools/gen_virtualhome_domain.py --check  # exits 1 when the file is out of date

What it derives:
- actions: every `[Action]` in either archive, named lower_snake (`PutObjBack` -> `put_obj_back`), with
  as many parameters as the most objects any step of it has; parameters that some steps omit are optional.
  Keywords hold the original CamelCase name (`PutObjBack`) and its spaced form, so post-processing maps
  raw VirtualHome output onto the action.
- entities: every object in the programs and initial states, lower_snake (`HOME OFFICE` -> `home_office`).
  Objects that appear as the place of a `location` fact in an initial state are typed `room`; all others
  `object` (the root type; `room` is a subtype so that every parameter accepts every entity).
- instances: for every object that some program or initial state names with an instance number above 1
  (`<plate> (2)`), the highest such number (`plate: 3` -> entities `plate_2`, `plate_3`): two plates are
  two objects for the simulator; prompts list only the entities.
- what the archives lack but the VirtualHome simulator has: `PutIn` (put something inside a container;
  the evolving-graph simulator's programs use it, the ActivityPrograms never do) and the object classes
  of its scene graphs that no program names but that things stand on or in (`tvstand`, `wallshelf`...),
  both hand-kept below (SIMULATOR_ACTIONS, SCENE_OBJECTS).
- hand-kept sections: top-level keys after `actions:` in the existing file (the evaluation layer's
  `pddl:`) are carried over verbatim, so regeneration never drops another part's additions.
- kinds: each action's palette category in the editor (KINDS below), and their order (`kinds:`).
- roles: navigation-type actions (`role: navigation`) for the critical-action reduction in
  `cas.datasets.eup`: moving to, finding, turning to or looking at something that a later action uses.
"""

from __future__ import annotations

import argparse
import io
import json
import re
import sys
import tarfile
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
ARCHIVES = sorted((ROOT / "src/cas/datasets/data/virtualhome").glob("*.tar.gz"))
OUT = ROOT / "src/cas/domain/data/virtualhome.yaml"
# Actions whose job is to bring the agent to (or its attention onto) their object: a later action on the
# same object implies them. This is the domain knowledge the reduction needs; it lives in the YAML output.
NAVIGATION = {"Walk", "Run", "Find", "TurnTo", "LookAt"}
# The editor's palette: each action's kind (its category), the kinds in palette order. Presentational
# only; an action left out here (Wait) falls under `other`.
KINDS = {
    "moving": ("Walk", "Run", "Find", "TurnTo", "LookAt", "Enter", "Leave", "Climb", "Crawl", "Jump"),
    "handling": ("Grab", "PutBack", "PutIn", "PutObjBack", "PutOn", "PutOff", "Drop", "Throw", "Pour", "Pull",
                 "Push", "Open", "Close", "Cover", "Uncover", "Wrap", "Unwrap", "Fold", "Unfold", "Touch",
                 "Shake", "Squeeze", "Stir", "Cut", "Spread", "Break", "Knock"),
    "devices": ("SwitchOn", "SwitchOff", "PlugIn", "PlugOut", "Type", "Dial", "Call", "Text"),
    "talking": ("Greet", "Speak", "Talk", "Sing", "Laugh", "PointAt"),
    "cleaning": ("Wash", "Rinse", "Scrub", "Soak", "Sweep", "Vacuum", "Wipe", "Flush"),
    "body": ("Sit", "Lie", "Sleep", "WakeUp", "StandUp", "Stretch", "Dance", "Eat", "Drink", "Spit", "Brush",
             "Shave"),
    "pastimes": ("Read", "Write", "Play", "Watch", "Sew"),
}
KIND_OF = {camel: kind for kind, names in KINDS.items() for camel in names}
# Actions of VirtualHome's simulator (its scripts.Action) that no archive program uses but programs
# written for the simulator do: name -> number of objects.
SIMULATOR_ACTIONS = {"PutIn": 2}
# Object classes of VirtualHome's scene graphs (TrimmedTestScene1, the one the evolving-graph simulator's
# programs run in) that no ActivityProgram names: without them "the remote is on the TV stand" cannot be said.
SCENE_OBJECTS = {"ceilinglamp", "closetdrawer", "cpuscreen", "doorjamb", "orchid", "photoframe", "powersocket",
                 "stovefan", "tablelamp", "tvstand", "walllamp", "wallshelf"}

_STEP = re.compile(r"^\[(\w+)\]((?:\s*<[^<>]+>\s*\([\d.]+\))*)\s*$")
_OBJ = re.compile(r"<([^<>]+)>\s*\(([\d.]+)\)")


def snake(name: str) -> str:
    """`PutObjBack` -> `put_obj_back`; `HOME OFFICE` -> `home_office`."""
    spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name.strip()) if not name.isupper() else name
    return re.sub(r"[^a-z0-9]+", "_", spaced.lower()).strip("_")


def spaced(camel: str) -> str:
    return re.sub(r"(?<=[a-z])(?=[A-Z])", " ", camel).lower()


def _instance(number: str) -> int:
    """`2` or `2.411` (instance, scene node id) -> 2."""
    return int(float(number.split(".")[0] or 1))


def scan() -> tuple[dict, Counter, set, set, dict]:
    arities: dict[str, Counter] = defaultdict(Counter)
    uses: Counter = Counter()
    objects: set[str] = set(SCENE_OBJECTS)
    rooms: set[str] = set()
    instances: dict[str, int] = defaultdict(int)
    for archive in ARCHIVES:
        with tarfile.open(archive) as tar:
            for member in tar.getmembers():
                if not member.isfile():
                    continue
                text = tar.extractfile(member).read().decode("utf-8")
                if "/withoutconds/" in member.name:
                    for line in text.splitlines()[2:]:
                        m = _STEP.match(line.strip())
                        if not m:
                            continue
                        objs = _OBJ.findall(m.group(2))
                        arities[m.group(1)][len(objs)] += 1
                        uses[m.group(1)] += 1
                        objects.update(snake(o) for o, _ in objs)
                        for o, n in objs:
                            instances[snake(o)] = max(instances[snake(o)], _instance(n))
                elif member.name.endswith(".json"):
                    for fact in json.loads(text):
                        for pred, args in fact.items():
                            pairs = args if args and isinstance(args[0], list) else [args]
                            objects.update(snake(p[0]) for p in pairs)
                            for p in pairs:
                                instances[snake(p[0])] = max(instances[snake(p[0])], _instance(str(p[1])))
                            if pred == "location" and len(pairs) == 2:
                                rooms.add(snake(pairs[1][0]))
    for camel, n in SIMULATOR_ACTIONS.items():
        arities.setdefault(camel, Counter({n: 0}))
    return arities, uses, objects, rooms, {k: v for k, v in instances.items() if v > 1}


# Editors with a YAML language server complete and check the file against the format's JSON Schema.
SCHEMA_LINE = "# yaml-language-server: $schema=domain.schema.json"
DEFAULT_MODEL = ("smollm2+adapter=smollm2-virtualhome-edit+mode=edit+examples=virtualhome-eup@train+similarity=words"
                 "+candidates=3+verifiers=consensus=1,neighbours=1+settle=on+clauses=on+order=off+opposites=on"
                 "+generators=model,template+complete=on")
# Words people use in their descriptions for an action whose VirtualHome verb they seldom write ("turn
# on the dishwasher" for SwitchOn), so the command's parts ask for it (+clauses) and its opposite is
# ruled out (+opposites). Only words that mean that action alone: "put" and "take" mean several.
PEOPLES_WORDS = {"SwitchOn": ["turn on"], "SwitchOff": ["turn off"]}


def render() -> str:
    arities, uses, objects, rooms, instances = scan()
    out = io.StringIO()
    w = out.write
    w("# GENERATED by tools/gen_virtualhome_domain.py from the vendored VirtualHome ActivityPrograms\n")
    w("# (src/cas/datasets/data/virtualhome/, MIT licence, Puig et al. 2018). Do not edit by hand: edit the\n")
    w("# script and run it again. Everything a program or an initial state names is here.\n")
    w(f"{SCHEMA_LINE}\n")
    w("name: virtualhome\n")
    w('description: "The VirtualHome ActivityPrograms vocabulary (Puig et al., CVPR 2018): ')
    w(f'{len(arities)} actions over {len(objects)} household objects and rooms."\n')
    w("# `--model default` here: the SmolLM2 LoRA fine-tuned to edit the nearest training program (chosen on\n")
    w("# the dev split, docs/pipeline-settings.md), editing programs of the VirtualHome EUP training split;\n")
    w("# a sentence the chosen edit leaves out is translated on its own (+clauses=on); the edit's steps are\n")
    w("# not reordered by the PDDL (+order=off: the small editor's doubled steps made it shuffle them, dev split);\n")
    w("# a step the command's words rule out goes (+opposites=on: \"turn the dishwasher on\" not switched off);\n")
    w("# a command worded as a training description is, other objects in their places, takes its program\n")
    w("# (+generators=model,template); steps most neighbours share that reach what they reach are added\n")
    w("# (+complete=on).\n")
    w(f"default_model: {DEFAULT_MODEL}\n")
    w("plan_style: key_steps   # people write the key steps and leave the obvious ones out\n\n")
    w("types:\n  object: null\n  room: object\n\n")
    w("entities:\n  room:\n")
    for name in sorted(rooms):
        w(f"    - {name}\n")
    w("  object:\n")
    for name in sorted(objects - rooms):
        w(f"    - {name}\n")
    w("\n# Further instances (`plate: 3` -> plate_2, plate_3): objects the simulator keeps apart; prompts\n")
    w("# list only the entities above.\n")
    w("instances:\n")
    for name in sorted(instances):
        w(f"  {name}: {instances[name]}\n")
    w("\n# role: navigation marks actions that a later action on the same object implies\n")
    w("# (cas.datasets.eup, the critical-action reduction). uses: steps in both archives together.\n")
    w("# kind: the editor's palette category (KINDS in the script); kinds: their order in the palette.\n")
    w(f"kinds: [{', '.join(KINDS)}]\n")
    w("actions:\n")
    for camel in sorted(arities, key=snake):
        counts = arities[camel]
        most, least = max(counts), min(counts)
        w(f"  {snake(camel)}:\n")
        w(f"    description: \"{spaced(camel)} (VirtualHome {camel})\"\n")
        if most == 0:
            w("    params: []\n")
        else:
            w("    params:\n")
            names = ("object", "target")
            for i in range(most):
                opt = ", optional: true" if i >= least else ""
                w(f"      - {{name: {names[i]}, types: [object]{opt}}}\n")
        keywords = [camel] + ([spaced(camel)] if spaced(camel) != camel.lower() else []) + PEOPLES_WORDS.get(camel, [])
        w(f"    keywords: [{', '.join(keywords)}]\n")
        if camel in NAVIGATION:
            w("    role: navigation\n")
        if camel in KIND_OF:
            w(f"    kind: {KIND_OF[camel]}\n")
        if camel in SIMULATOR_ACTIONS:
            w("    # not in the archives: an action of VirtualHome's simulator (SIMULATOR_ACTIONS)\n")
        else:
            w(f"    # uses: {uses[camel]}; objects per step: {dict(sorted(counts.items()))}\n")
    return out.getvalue()


def kept_tail(existing: str) -> str:
    """Hand-kept top-level sections after `actions:` (e.g. the evaluation layer's `pddl:`), kept verbatim.

    Everything from the first top-level key after the generated `actions:` block (with the comment lines
    right above it) to the end of the file survives regeneration.
    """
    lines = existing.splitlines(keepends=True)
    try:
        start = next(i for i, line in enumerate(lines) if line.startswith("actions:"))
    except StopIteration:
        return ""
    for i in range(start + 1, len(lines)):
        if re.match(r"^[A-Za-z_][\w-]*\s*:", lines[i]):
            j = i
            while j > start + 1 and (lines[j - 1].startswith("#") or not lines[j - 1].strip()):
                j -= 1
            return "".join(lines[j:])
    return ""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the committed file differs")
    args = parser.parse_args()
    if not ARCHIVES:
        print("no archives under src/cas/datasets/data/virtualhome/", file=sys.stderr)
        return 2
    text = render()
    if OUT.exists():
        tail = kept_tail(OUT.read_text(encoding="utf-8"))
        if tail:
            text += tail if tail.startswith("\n") else "\n" + tail
    if args.check:
        same = OUT.exists() and OUT.read_text(encoding="utf-8") == text
        print("up to date" if same else f"{OUT} is out of date: run tools/gen_virtualhome_domain.py")
        return 0 if same else 1
    OUT.write_text(text, encoding="utf-8")
    print(f"wrote {OUT.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
