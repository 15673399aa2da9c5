"""The CLI's happy paths with a scripted model named on the command line (`--model scripted:FILE`),
so they run without the real model; and the entry points (`cas --version`, `python -m cas`)."""

import json
import subprocess
import sys

import pytest
from typer.testing import CliRunner

from cas.cli import app
from cas.pipeline.scripted import ENTITY_PROMPT_MARKER
from cas.version import __version__

runner = CliRunner()


@pytest.fixture
def script(tmp_path):
    path = tmp_path / "script.json"
    path.write_text(json.dumps({"responses": {ENTITY_PROMPT_MARKER: "soda, kitchen"},
                                "default": "move_to(kitchen)\ngrab(soda)\ndeliver(soda, user)\nwait()"}))
    return path


def test_translate_prints_actions_then_reads_them_from_the_cache(script, cas_home):
    out = runner.invoke(app, ["translate", "Bring me a soda from the kitchen", "--model", f"scripted:{script}"])
    assert out.exit_code == 0, out.output
    assert out.output.splitlines() == ["move_to(kitchen)", "grab(soda)", "deliver(soda, user)"]
    out = runner.invoke(app, ["translate", "Bring me a soda from the kitchen", "--model", f"scripted:{script}", "--json"])
    data = json.loads(out.output)
    assert data["cached"] is True and data["model"].startswith("scripted@sha256:")
    assert [r["reason"] for r in data["removed"]] == ["extraneous: wait does nothing"]


def test_translate_warns_of_what_the_domain_has_no_entity_for(script, cas_home):
    out = runner.invoke(app, ["translate", "Bring me a soda and the newspaper", "--model", f"scripted:{script}"])
    assert out.exit_code == 0, out.output
    assert out.stdout.splitlines() == ["move_to(kitchen)", "grab(soda)", "deliver(soda, user)"]
    assert "cas: warning: the home domain has no entity for 'newspaper'" in out.stderr
    quiet = runner.invoke(app, ["translate", "Bring me a soda from the kitchen", "--model", f"scripted:{script}"])
    assert "warning" not in quiet.stderr


def test_translate_file_gives_json_lines_with_an_error_record(script, tmp_path):
    commands = tmp_path / "commands.txt"
    commands.write_text("Bring me a soda\n\n" + "y" * 600 + "\n")
    out = runner.invoke(app, ["translate", "--file", str(commands), "--model", f"scripted:{script}", "--no-cache"])
    assert out.exit_code == 0, out.output
    first, second = [json.loads(line) for line in out.output.strip().splitlines()]
    assert first["actions"][1] == {"name": "grab", "args": ["soda"]} and "error" in second


def test_translate_file_warns_of_what_the_domain_has_no_entity_for_with_the_line(script, tmp_path, cas_home):
    commands = tmp_path / "commands.txt"
    commands.write_text("Bring me a soda from the kitchen\nBring me a soda and the newspaper\n")
    out = runner.invoke(app, ["translate", "--file", str(commands), "--model", f"scripted:{script}"])
    assert out.exit_code == 0, out.output
    assert [json.loads(line)["unknown_words"] for line in out.stdout.strip().splitlines()] == [[], ["newspaper"]]
    assert f"cas: {commands}:2: warning: the home domain has no entity for 'newspaper'" in out.stderr
    assert f"{commands}:1:" not in out.stderr


def test_a_bad_script_is_one_line_and_exit_3(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("[1, 2]")
    out = runner.invoke(app, ["translate", "hi", "--model", f"scripted:{bad}"])
    assert out.exit_code == 3 and out.output.startswith("cas: ") and len(out.output.strip().splitlines()) == 1


def test_version_and_python_dash_m():
    out = runner.invoke(app, ["--version"])
    assert out.exit_code == 0 and out.output.strip() == f"cas {__version__}"
    done = subprocess.run([sys.executable, "-m", "cas", "--version"], capture_output=True, text=True, timeout=60)
    assert done.returncode == 0 and done.stdout.strip() == f"cas {__version__}"
