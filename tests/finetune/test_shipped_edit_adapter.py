"""The edit-mode adapter that ships: complete, matching its manifest, trained at scale with a learning
curve, and through the real embedded model an editor of the retrieved neighbour, not an echo of it."""


import pytest

from cas.llm.adapters import adapter_path
from tests.finetune.shipped import checked_manifest

NAME = "smollm2-virtualhome-edit"


def test_edit_adapter_matches_its_manifest_and_was_trained_at_scale():
    manifest = checked_manifest(NAME)
    assert manifest["hyperparameters"]["prompt"] == "edit"
    assert manifest["steps"] >= 1000
    assert manifest["data"]["train_split"] == "train-fit" and manifest["data"]["validation_split"] == "dev"
    curve = manifest["losses"]["validation_curve"]
    assert len(curve) >= 10 and curve[-1][1] < curve[0][1]  # a learning curve that went down


@pytest.mark.model
def test_edit_adapter_edits_the_neighbour_towards_the_command():
    from cas.actions import parse_sequence
    from cas.domain.load import load_domain
    from cas.domain.model import Example
    from cas.llm.registry import get_llm
    from cas.pipeline.pipeline import Pipeline, PipelineConfig

    domain = load_domain("virtualhome")
    neighbour = Example("Go to the kitchen and turn on the stove.",
                        tuple(parse_sequence("walk(kitchen)\nswitch_on(stove)")))
    llm = get_llm("smollm2", adapter=str(adapter_path(NAME)), use_cache=False)
    result = Pipeline(domain, llm, PipelineConfig(mode="edit"), examples=[neighbour]).translate(
        "Go to the living room and turn on the television.")
    names = {arg for action in result.actions for arg in action.args}
    assert "television" in names  # the command's object, not the neighbour's stove
    assert result.raw["translation"].strip()


def test_virtualhomes_default_takes_templates_and_completes_from_the_neighbours():
    """Both chosen on the dev split and ahead of the default before on every measure there and on
    validation (docs/pipeline-settings.md, "Templates and completion on VirtualHome")."""
    from cas.domain.load import load_domain
    from cas.llm.registry import spec_options
    from cas.pipeline.pipeline import config_from_options, resolve_default

    config = config_from_options(spec_options(resolve_default("default", load_domain("virtualhome")))[1])
    assert "template" in config.generators and "model" in config.generators
    assert config.completion


@pytest.mark.model
def test_virtualhomes_default_writes_a_training_programs_steps_for_its_own_description():
    """A command worded as a pool description is (here: that description) gets its author's program,
    steps the small editor drops included, with no model call (the `template` generator)."""
    from cas.datasets.pools import example_pool, pipeline_from_spec
    from cas.domain.load import load_domain

    domain = load_domain("virtualhome")
    pipeline = pipeline_from_spec(domain, "default", use_cache=False)
    pool = example_pool("virtualhome-eup@train")
    example = next(e for e in pool if len(e.actions) >= 6 and len(e.command.split()) >= 12
                   and sum(1 for o in pool if o.command == e.command) == 1)
    result = pipeline.translate(example.command)
    assert result.chosen == "template" and result.raw["translation"] == ""
    steps = [str(a) for a in result.actions]
    assert sum(1 for a in map(str, example.actions) if a in steps) >= len(example.actions) - 1
