"""The domain shapes the pretrained prompt (action descriptions, `plan_style`) and the step limit
(`max_steps`, `--max-steps`, `+steps=`); the edit and fine-tuned prompts stay byte for byte as the
shipped adapters were trained on them. Real domain files, the real loader and the real CLI."""

import json

import pytest
from typer.testing import CliRunner

from cas.cli import app
from cas.domain.load import load_domain, parse_domain
from cas.errors import BadInputError, DomainError
from cas.llm.registry import spec_options
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.scripted import ENTITY_PROMPT_MARKER
from cas.pipeline.translate import translation_prompt

COMMAND = "bring me a soda"
ENTITIES = ["soda", "user"]

# Captured before the domain shaped the pretrained prompt: these two must never change.
EDIT_PROMPT = ('Task: "Bring me a soda from the kitchen."\nmove_to(kitchen)\ngrab(soda)\ndeliver(soda, user)\n\n'
               'The entities in the environment are as follows: soda, user\n\n'
               'Your task in NL is as follows:\n"bring me a soda"\n')
FINETUNED_PROMPT = ('You are a robot. Given a task expressed in NL, you need to produce the steps necessary to '
                    'achieve the goals of the task.\n\nThe entities in the environment are as follows: soda, user\n\n'
                    'Your task in NL is as follows:\n"bring me a soda"\n')
KEY_STEPS = "only the key steps a person would write"
EVERY_STEP = "every step the robot must take"


def home_with(extra: str):
    """The shipped home domain with `extra` top-level keys in place of its own (its PDDL found beside the
    real file)."""
    real = load_domain("home")
    assert real.source is not None
    keys = {line.split(":", 1)[0] for line in extra.splitlines() if ":" in line}
    own = [line for line in real.source.read_text(encoding="utf-8").splitlines() if line.split(":", 1)[0] not in keys]
    return parse_domain(extra + "\n" + "\n".join(own) + "\n", real.source)


def test_pretrained_prompt_lists_each_action_with_its_description():
    domain = load_domain("home")
    prompt = translation_prompt(domain, COMMAND, ENTITIES, "pretrained", domain.examples[:1])
    for action in domain.actions.values():
        assert f"\n{action.signature()}: {action.description}\n" in prompt
    assert "grab(object): grab an object" in prompt


def test_edit_and_finetuned_prompts_are_unchanged():
    domain = home_with("plan_style: every_step")  # the domain's prompt settings do not reach them
    assert translation_prompt(domain, COMMAND, ENTITIES, "edit", domain.examples[:1]) == EDIT_PROMPT
    assert translation_prompt(domain, COMMAND, ENTITIES, "finetuned", domain.examples[:1]) == FINETUNED_PROMPT
    assert translation_prompt(load_domain("home"), COMMAND, ENTITIES, "edit", domain.examples[:1]) == EDIT_PROMPT


def test_plan_style_chooses_the_sentence():
    default = translation_prompt(load_domain("home"), COMMAND, ENTITIES)
    assert KEY_STEPS in default and EVERY_STEP not in default
    every = translation_prompt(home_with("plan_style: every_step"), COMMAND, ENTITIES)
    assert EVERY_STEP in every and KEY_STEPS not in every
    assert translation_prompt(home_with("plan_style: key_steps"), COMMAND, ENTITIES) == default


FIVE_STEPS = "move_to(kitchen)\nfind(soda)\ngrab(soda)\nmove_to(living_room)\ndeliver(soda, user)"


def _run(domain, config):
    llm = ScriptedLLM(lambda p: "soda, kitchen, user" if ENTITY_PROMPT_MARKER in p else FIVE_STEPS)
    result = Pipeline(domain, llm, config).translate("Bring me a soda from the kitchen")
    return result, llm.params[-1]


def test_domain_max_steps_caps_the_grammar_and_the_plan():
    result, params = _run(load_domain("home"), PipelineConfig())
    assert len(result.actions) == 5 and params.grammar and "{1,8}" in params.grammar
    result, params = _run(home_with("max_steps: 3"), PipelineConfig())
    assert params.grammar and "{1,3}" in params.grammar
    assert [str(a) for a in result.actions] == ["move_to(kitchen)", "find(soda)", "grab(soda)"]
    assert [r.reason for r in result.removed] == ["beyond the step limit (3)"] * 2
    result, _ = _run(home_with("max_steps: 3"), PipelineConfig(constrained=False))  # no grammar: still capped
    assert len(result.actions) == 3


def test_config_max_steps_wins_over_the_domain():
    result, params = _run(home_with("max_steps: 3"), PipelineConfig(max_steps=4))
    assert params.grammar and "{1,4}" in params.grammar and len(result.actions) == 4
    assert params.max_tokens == 160  # as before for short plans; a long limit gets room to finish
    assert _run(home_with("max_steps: 3"), PipelineConfig(max_steps=20))[1].max_tokens == 400
    assert config_from_options(spec_options("smollm2+steps=2")[1]).max_steps == 2
    with pytest.raises(BadInputError, match="steps"):
        config_from_options(spec_options("smollm2+steps=many")[1])


def test_cli_max_steps(tmp_path, cas_home):
    script = tmp_path / "script.json"
    script.write_text(json.dumps({"responses": {ENTITY_PROMPT_MARKER: "soda, kitchen"}, "default": FIVE_STEPS}))
    runner = CliRunner()
    out = runner.invoke(app, ["translate", "Bring me a soda from the kitchen", "--model", f"scripted:{script}",
                              "--max-steps", "2", "--no-cache"])
    assert out.exit_code == 0, out.output
    assert out.output.splitlines() == ["move_to(kitchen)", "find(soda)"]
    out = runner.invoke(app, ["translate", "hi", "--model", f"scripted:{script}", "--max-steps", "0"])
    assert out.exit_code != 0 and "max-steps" in out.output


def test_evaluate_records_max_steps_in_the_model_spec():
    from cas.cli.evaluate import _with_steps

    assert _with_steps("smollm2", 3) == "smollm2+steps=3"
    assert _with_steps("smollm2+steps=5", 3) == "smollm2+steps=5"  # the spec's own option wins
    assert _with_steps("anchor:human", 3) == "anchor:human"
    assert _with_steps("smollm2", None) == "smollm2"


@pytest.mark.parametrize("line, key", [("plan_style: every_steps", "plan_style"), ("plan_style: 3", "plan_style"),
                                       ("max_steps: 0", "max_steps"), ("max_steps: many", "max_steps"),
                                       ("max_steps: true", "max_steps")])
def test_bad_values_are_one_line_errors_naming_the_key(line, key):
    with pytest.raises(DomainError) as caught:
        home_with(line)
    message = str(caught.value)
    assert "\n" not in message and key in message
