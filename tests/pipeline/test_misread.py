"""Steps of an action whose keyword the command says only as a thing's name (cas.pipeline.misread)."""

from cas.actions import parse_sequence
from cas.llm.scripted import ScriptedLLM
from cas.pipeline.misread import misread_nouns, named_only
from cas.pipeline.parts import command_parts
from cas.pipeline.pipeline import Pipeline, config_from_options
from cas.pipeline.resolve import resolver_for


def misread(domain, command, program):
    mentions = resolver_for(domain).mentions(command)
    kept, gone = misread_nouns(domain, command, command_parts(domain, command, (), mentions), mentions,
                               list(parse_sequence(program)))
    return " ".join(map(str, kept)), [str(a) for a in gone]


def test_a_keyword_only_inside_a_things_name_is_read(home_domain):
    command = "Turn the vacuum off and put it back in the garage"
    assert named_only(home_domain, command, resolver_for(home_domain).mentions(command)) == {"vacuum"}
    # a name with no determiner before it may be the verb ("Vacuum the hallway" names the appliance too)
    hallway = "Vacuum the hallway"
    mentions = resolver_for(home_domain).mentions(hallway)
    assert [m.entity for m in mentions][:1] == ["vacuum"] and named_only(home_domain, hallway, mentions) == set()
    assert named_only(home_domain, "Put my vacuum away", resolver_for(home_domain).mentions("Put my vacuum away")) == {"vacuum"}


def test_the_step_of_a_misread_name_goes_but_never_the_whole_program(home_domain):
    command = "Turn the vacuum off and put it back in the garage"
    assert misread(home_domain, command, "vacuum(garage) deactivate(vacuum) move_to(garage)") == \
        ("deactivate(vacuum) move_to(garage)", ["vacuum(garage)"])
    assert misread(home_domain, "Vacuum the hallway", "vacuum(hallway)") == ("vacuum(hallway)", [])
    # a part that asks for the action by its verb keeps it
    assert misread(home_domain, "Put the vacuum in the garage and vacuum the kitchen", "vacuum(garage) vacuum(kitchen)")[1] == []
    assert misread(home_domain, "Turn off the vacuum", "vacuum(garage)") == ("vacuum(garage)", [])  # nothing else left


def test_the_pipeline_takes_the_misread_step_out_and_says_why(home_domain):
    command = "Turn the vacuum off and put it back in the garage"
    llm = ScriptedLLM(["vacuum(garage)\ndeactivate(vacuum)\nmove_to(garage)"] + ["vacuum(garage)\nmove_to(garage)"] * 3)
    result = Pipeline(home_domain, llm, config_from_options({"clauses": "on"})).translate(command)
    assert [str(a) for a in result.actions] == ["deactivate(vacuum)", "move_to(garage)"]
    assert any("only in the name of a thing" in r.reason for r in result.removed)
    off = Pipeline(home_domain, ScriptedLLM(["vacuum(garage)\ndeactivate(vacuum)\nmove_to(garage)"]),
                   config_from_options({"clauses": "off"})).translate(command)
    assert "vacuum(garage)" in [str(a) for a in off.actions]


def test_the_real_default_turns_the_vacuum_off_without_vacuuming(home_domain):
    """Through the real embedded model and the home's default."""
    from cas.datasets.pools import pipeline_from_spec

    pipeline = pipeline_from_spec(home_domain, "default", use_cache=False)
    steps = [str(a) for a in pipeline.translate("Turn the vacuum off and put it back in the garage").actions]
    assert "deactivate(vacuum)" in steps and not any(s.startswith("vacuum(") for s in steps)
