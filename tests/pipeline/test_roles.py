"""Two entities the other way round, put right by a parameter named after its preposition
(cas.pipeline.roles, `+roles=`), on the tabletop example domain (`stack(block, onto)`, `unstack(block, from)`)."""

from pathlib import Path

import pytest

from cas.actions import parse_sequence
from cas.domain.load import load_domain
from cas.domain.model import Example
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.pipeline import Pipeline, PipelineConfig, config_from_options
from cas.pipeline.resolve import resolver_for
from cas.pipeline.roles import PREPOSITIONS, put_away, put_in_their_roles

TABLETOP = Path(__file__).resolve().parents[2] / "examples" / "domains" / "tabletop" / "tabletop.yaml"


@pytest.fixture(scope="module")
def tabletop():
    return load_domain(TABLETOP)


def roles(domain, command: str, program: str) -> tuple[str, list[str]]:
    actions, swapped = put_in_their_roles(domain, command, resolver_for(domain).mentions(command), parse_sequence(program))
    return " ".join(map(str, actions)), [str(a) for a in swapped]


def test_the_entity_after_the_preposition_goes_in_the_parameter_named_after_it(tabletop):
    assert roles(tabletop, "Put the green block on the white block.", "pick_up(green_block) stack(white_block, green_block)") == (
        "pick_up(green_block) stack(green_block, white_block)", ["stack(green_block, white_block)"])
    assert roles(tabletop, "Take the red block off the blue one.", "unstack(blue_block, red_block)")[0] == "unstack(red_block, blue_block)"
    # a particle and articles may stand between; "on top of" is "on"
    assert roles(tabletop, "Put the green cube down on top of the blue cube.", "stack(blue_block, green_block)")[0] == \
        "stack(green_block, blue_block)"


def test_nothing_is_exchanged_where_the_command_does_not_say_so(tabletop):
    kept = "unstack(red_block, blue_block) put_down(red_block) pick_up(blue_block) stack(blue_block, red_block)"
    assert roles(tabletop, "Swap the red and blue blocks.", kept) == (kept, [])  # "and" is no preposition
    assert roles(tabletop, "Put the green block on the white block.", "stack(green_block, white_block)")[1] == []
    # the exchanged step is there already
    program = "stack(white_block, green_block) stack(green_block, white_block)"
    assert roles(tabletop, "Put the green block on the white block.", program) == (program, [])


def test_home_and_virtualhome_name_no_parameter_after_a_preposition(home_domain):
    """So the setting, on by default, changes nothing in either."""
    for domain in (home_domain, load_domain("virtualhome")):
        named = [(a.name, p.name) for a in domain.actions.values() for p in a.params[1:] if p.name.lower() in PREPOSITIONS]
        assert named == [], domain.name


def test_the_pipeline_exchanges_and_reports_it(tabletop):
    pool = [Example("Put the green block on the red block", tuple(parse_sequence("pick_up(green_block) stack(green_block, red_block)")))]
    assert PipelineConfig().roles is True
    answer = ["pick_up(green_block) stack(white_block, green_block)"]
    for switch, expected in (("on", "stack(green_block, white_block)"), ("off", "stack(white_block, green_block)")):
        cfg = config_from_options({"mode": "edit", "roles": switch, "runnable": "off"})
        result = Pipeline(tabletop, ScriptedLLM(answer), cfg, examples=pool).translate("Put the green block on the white block")
        assert str(result.actions[-1]) == expected
        assert [str(a) for a in result.swapped] == ([expected] if switch == "on" else [])
        assert result.to_dict()["swapped"] == [a.to_dict() for a in result.swapped]


@pytest.mark.model
def test_through_the_embedded_model_the_blocks_of_a_command_s_on_are_exchanged_into_their_roles(tabletop):
    """Through the real default model: where the command says "<A> on <B>", each exchanged step stacks A
    on B, and some answer of the model's needs it. Without the worked examples' templates, which say
    these commands as the file's "Put the white block on the green one" and ask the model nothing, and
    without the keyword reading, which stacks as the command says and wins a tie."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(tabletop, "default+generators=model", use_cache=False)
    commands = {"Put the green block on the white block.": ("green_block", "white_block"),
                "Put the yellow block on the red block.": ("yellow_block", "red_block"),
                "Move the green cube onto the yellow cube.": ("green_block", "yellow_block")}
    exchanged = 0
    for command, (a, b) in commands.items():
        result = pipeline.translate(command)
        assert all(str(s) == f"stack({a}, {b})" for s in result.swapped), command
        exchanged += len(result.swapped)
    assert exchanged  # the model writes some of them the other way round, which the setting puts right


def away(domain, command: str, program: str) -> tuple[str, list[str]]:
    actions, moved = put_away(domain, command, resolver_for(domain).mentions(command), parse_sequence(program))
    return " ".join(map(str, actions)), [str(a) for a in moved]


def test_a_thing_put_away_or_back_goes_where_the_domain_keeps_it(tmp_path):
    """"Mow the grass and then put the rake away" as `put(rake, lawn)`: the rake is kept in the shed."""
    from tests.user_domains import GARDEN, SCHOOL, write_domain

    garden = load_domain(write_domain(tmp_path, GARDEN))
    assert away(garden, "Mow the grass and then put the rake away.", "go_to(lawn) mow(lawn) take(rake) put(rake, lawn)") == (
        "go_to(lawn) mow(lawn) take(rake) put(rake, shed)", ["put(rake, shed)"])
    school = load_domain(write_domain(tmp_path, SCHOOL))
    assert away(school, "Play catch in the classroom, then put back the balls.",
                "go_to(classroom) pick_up(balls) put_down(balls, classroom)")[1] == ["put_down(balls, gym)"]
    # a place the clause names, a thing put down with no "away" or "back", and a thing the domain
    # keeps nowhere stay as they are
    for command, program in (("Put the rake back on the patio.", "take(rake) put(rake, patio)"),
                             ("Mow the lawn and leave the rake there.", "mow(lawn) take(rake) put(rake, lawn)"),
                             ("Put the rake away and mow the lawn.", "take(rake) put(rake, shed) mow(lawn)")):
        assert away(garden, command, program)[1] == [], command
    home = load_domain("home")
    assert away(home, "Put the keys away.", "grab(keys) place(keys, desk)")[1] == []


def test_the_embedded_model_puts_the_rake_away_in_the_shed(tmp_path):
    """Through the embedded model and a domain written as a new user would: the rake goes back to the shed,
    from the lawn the robot has just mowed."""
    from cas.datasets.pools import pipeline_from_spec
    from tests.user_domains import GARDEN, write_domain

    garden = load_domain(write_domain(tmp_path, GARDEN))
    steps = [str(a) for a in pipeline_from_spec(garden, "default", use_cache=False)
             .translate("Mow the grass and then put the rake away.").actions]
    assert "put(rake, shed)" in steps and "put(rake, lawn)" not in steps
    assert steps.index("mow(lawn)") < steps.index("put(rake, shed)")
