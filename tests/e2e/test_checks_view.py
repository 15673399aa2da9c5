"""The check panel in the real browser with the real PDDL checker (a scripted model, so the programs
are known): wrong programs are not called fine, every message is plain words in the blocks' own
notation, and the step-through view shows the state after each step."""

from __future__ import annotations

import re

import pytest

from tests.e2e.harness import browser_page, chromium_missing_reason, serve

_missing = chromium_missing_reason()
pytestmark = pytest.mark.skipif(_missing is not None, reason=_missing or "")

MISMATCH = "Turn off the lamp and vacuum the living room"
FETCH = "Fetch the soda please"
UNKNOWN = "Fetch the soda and the newspaper"
PROGRAMS = {MISMATCH: "activate(living_room_lamp)",
            FETCH: 'open(table)\ndeliver(soda, user)\nsay("Here you are")',
            UNKNOWN: "grab(soda)\ndeliver(soda, user)"}


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    from cas.llm.scripted import ScriptedLLM, by_fragment
    from cas.pipeline.scripted import ENTITY_PROMPT_MARKER
    from cas.web.app import create_app

    tmp = tmp_path_factory.mktemp("checks-view")
    llm = ScriptedLLM(by_fragment({ENTITY_PROMPT_MARKER: "soda, lamp", **PROGRAMS}))
    # the repairs of the home default would mend these programs (the lamp turned off, the dropped
    # clause translated, the soda taken before it is delivered); the panel must be seen with the wrong ones
    model = "default+clauses=off+opposites=off+fetch=off"
    with serve(create_app(model=model, llm=llm, db_path=tmp / "e.db")) as url, browser_page(tmp / "profile") as p:
        p.goto(url + "/")
        p.wait_for_selector("body[data-ready=true]", timeout=30_000)
        yield p


def _make_blocks(page, command: str, steps: int) -> None:
    page.fill("#command", command)
    page.click("#translate")
    page.wait_for_function(
        "([c, n]) => document.getElementById('command-shown').textContent === c"
        " && document.querySelectorAll('#checks li[data-status]').length === n"
        " && document.getElementById('checking').hidden", arg=[command, steps], timeout=60_000)


def test_a_command_about_what_the_domain_lacks_says_so_under_the_command(page):
    _make_blocks(page, UNKNOWN, 2)
    notice = page.locator("#unknown")
    assert notice.is_visible() and "has no entity for 'newspaper'" in notice.inner_text()
    _make_blocks(page, FETCH, 3)
    assert not notice.is_visible()


def test_a_program_that_does_not_do_what_was_asked_is_not_shown_as_fine(page):
    _make_blocks(page, MISMATCH, 1)
    page.wait_for_selector("#check-flags li", timeout=30_000)
    flags = page.locator("#check-flags li")
    assert flags.count() == 2
    assert "nothing does 'vacuum the living room'" in flags.nth(1).inner_text()
    assert "asks to turn a device off" in flags.nth(0).inner_text()
    summary = page.locator("#check-summary")
    assert summary.get_attribute("data-status") == "mismatch" and "fine" not in summary.inner_text()
    step = page.locator('#checks li[data-index="0"]')
    assert step.get_attribute("data-status") == "ok" and step.get_attribute("data-flagged") == "true"
    assert "fine" not in step.inner_text() and "step 1 would turn a device on" in step.inner_text()
    mark = page.evaluate("""() => window.casEditor.workspace.getBlockById(window.casEditor.blockIds()[0])
        .getField('STATUS').getValue()""")
    assert mark == "\u2691"  # the block is not marked fine either


def test_every_message_is_plain_words_in_the_blocks_notation(page):
    _make_blocks(page, FETCH, 3)
    panel = page.inner_text("#checks")
    assert "this can never happen: the table cannot be opened" in panel
    assert "the robot must be holding the soda first" in panel
    assert "implied: move to kitchen, open refrigerator, grab soda" in panel
    assert not re.search(r"\w\(|_|\bnot a\b|needs \(", panel), panel  # no call notation, no PDDL, no names
    # each step is written as its block reads on the page
    shown = page.eval_on_selector_all("#checks li[data-status] .action", "els => els.map(e => e.textContent)")
    on_blocks = page.evaluate("""() => window.casEditor.blockIds().map((id) => {
        const block = window.casEditor.workspace.getBlockById(id);
        return block.inputList.flatMap((i) => i.fieldRow).filter((f) => f.name !== 'STATUS')
          .map((f) => f instanceof Blockly.FieldTextInput ? JSON.stringify(f.getText()) : f.getText())
          .filter((t) => t.trim()).join(' ');
    })""")
    assert shown == on_blocks == ["open table", "deliver soda location user", 'say "Here you are"']
    # the summary is plain too, and not "fine"
    assert page.inner_text("#check-summary") == "1 step cannot happen; 1 step needs steps before it"


def test_stepping_through_shows_the_state_after_each_step(page):
    _make_blocks(page, FETCH, 3)
    view = page.locator("#planview")
    page.wait_for_selector("#planview[data-position='0']")
    assert "Before the first step" in page.inner_text("#plan-where")
    state = page.inner_text("#plan-state")
    assert "the robot is at the hallway" in state and "the soda is at the refrigerator" in state
    assert page.get_attribute("#plan-slider", "max") == "3"

    page.click("#plan-next")  # step 1 cannot happen: nothing changes
    assert view.get_attribute("data-position") == "1"
    assert "It cannot happen, so nothing changes" in page.inner_text("#plan-where")
    assert page.inner_text("#plan-changes") == "nothing changes"

    page.click("#plan-next")  # deliver, with the steps it needs first
    where = page.inner_text("#plan-where")
    assert "After step 2 of 3: deliver soda location user" in where and "move to kitchen, open refrigerator" in where
    changes = page.inner_text("#plan-changes")
    for line in ("now: the user has the soda", "now: the refrigerator is open", "now: the robot is at the user",
                 "no longer: the robot is at the hallway", "no longer: the soda is at the refrigerator"):
        assert line in changes
    assert "the refrigerator is open" in page.inner_text("#plan-state")

    page.fill("#plan-slider", "0")  # the slider goes back to the start
    assert view.get_attribute("data-position") == "0"
    assert "the refrigerator is open" not in page.inner_text("#plan-state")
    page.click("#plan-next")
    page.click("#plan-prev")
    assert view.get_attribute("data-position") == "0" and page.is_disabled("#plan-prev")
