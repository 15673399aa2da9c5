"""The VirtualHome loader: counts match the archives, lines parse into typed steps, problems are reported."""

import io
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest

from cas.actions import Action
from cas.datasets.virtualhome import read_archive, read_programs, step_action, to_item
from cas.domain.load import load_domain
from cas.errors import DatasetError

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("variant, count", [("withdoor", 2821), ("morepreconds", 2807)])
def test_counts_match_the_archives(variant, count):
    programs = read_programs(variant)
    assert len(programs) == count
    assert len({p.key for p in programs}) == count


def test_a_program_is_typed_with_instances_and_initial_state():
    program = next(p for p in read_programs("withdoor") if p.key == "results_intentions_march-13-18/file1002_1")
    assert program.title == "Work"
    assert program.description == "work on the computer using keyboard and mouse"
    assert program.steps[0].action == "Walk"
    assert program.steps[0].objects == (("home_office", "1"),)
    assert ("is_off", "computer", "1") in program.initstate
    item = to_item(program)
    assert item.id == "withdoor/results_intentions_march-13-18/file1002_1"
    assert item.reference[:3] == (Action("walk", ("home_office",)), Action("find", ("chair",)), Action("sit", ("chair",)))
    assert ("location", "chair", "home_office") in item.initial_state
    assert item.commands == ("work on the computer using keyboard and mouse",)


def test_every_step_is_admissible_in_the_generated_domain():
    domain = load_domain("virtualhome")
    for variant in ("withdoor", "morepreconds"):
        for program in read_programs(variant):
            for action in to_item(program).reference:
                assert domain.check(action) is None, (program.id, action)


def test_morepreconds_keys_are_a_subset_of_withdoor():
    assert {p.key for p in read_programs("morepreconds")} <= {p.key for p in read_programs("withdoor")}


def _tar(tmp_path, files: dict[str, str]) -> Path:
    path = tmp_path / "bad.tar.gz"
    with tarfile.open(path, "w:gz") as tar:
        for name, text in files.items():
            data = text.encode()
            info = tarfile.TarInfo(f"root/{name}")
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
    return path


def test_malformed_lines_are_reported_with_file_and_line(tmp_path):
    path = _tar(tmp_path, {
        "withoutconds/f/a.txt": "Title\nDescription\n\n\n[Walk] <KITCHEN> (1)\nWalk to the kitchen\n[Grab] <CUP> (1)\n",
        "initstate/f/a.json": "[]",
        "withoutconds/f/b.txt": "Other\nDesc\n\n\n[Sit] <CHAIR> (1)\n",
        "initstate/f/b.json": "{not json",
    })
    result = read_archive(path, "test")
    assert [p.key for p in result.programs] == ["f/a", "f/b"]
    assert [s.action for s in result.programs[0].steps] == ["Walk", "Grab"]
    messages = [str(p) for p in result.problems]
    assert any("withoutconds/f/a.txt:6:" in m and "Walk to the kitchen" in m for m in messages)
    assert any("initstate/f/b.json" in m and "not JSON" in m for m in messages)


def test_a_missing_archive_is_a_dataset_error(tmp_path):
    with pytest.raises(DatasetError):
        read_archive(tmp_path / "nope.tar.gz", "x")


def test_virtualhome_domain_is_generated_from_the_archives():
    domain = load_domain("virtualhome")
    assert len(domain.actions) == 77  # the archives' 76 and the simulator's PutIn
    assert [p.name for p in domain.actions["put_in"].params] == ["object", "target"]
    assert domain.entity("plate_2") is not None and "plate_2" not in domain.entities  # an instance
    assert "tvstand" in domain.entities  # a scene object no program names
    assert "putobjback" in domain.actions["put_obj_back"].keywords  # the original CamelCase name
    assert domain.actions["pour"].min_arity == 2
    assert [p.optional for p in domain.actions["sit"].params] == [False, True]  # Sit has 1 or 2 objects
    assert "home_office" in domain.entities and domain.is_a("kitchen", "room")
    check = subprocess.run([sys.executable, str(ROOT / "tools/gen_virtualhome_domain.py"), "--check"],
                           capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr


def test_instances_and_implied_rooms():
    from cas.datasets.virtualhome import completed_state, entity_name, parse_program

    assert entity_name("plate", "1") == "plate" and entity_name("plate", "2") == "plate_2"
    assert entity_name("light", "2.411") == "light_2"  # a simulator program's instance.node
    program = parse_program("f/x", "t", "T\nd\n\n[PutBack] <plate> (2) <sink> (1)\n[SwitchOn] <light> (2.411)\n")
    assert [str(step_action(s)) for s in program.steps] == ["put_back(plate_2, sink)", "switch_on(light_2)"]
    state = completed_state((("location", "cabinet", "kitchen"), ("inside", "box", "cabinet"), ("in", "cup", "box"),
                             ("atreach", "spoon", "cup")))
    assert {("location", "box", "kitchen"), ("location", "cup", "kitchen"), ("location", "spoon", "kitchen")} <= set(state)
