"""The editor's other controls in the real browser, with a scripted model and a scripted checker so
that what is on screen is known: insert implied steps, restore a removed action, export, delete a
saved program, and errors from the server shown on the page as text."""

from __future__ import annotations

import pytest

from tests.e2e.harness import browser_page, chromium_missing_reason, serve

_missing = chromium_missing_reason()
pytestmark = pytest.mark.skipif(_missing is not None, reason=_missing or "")


def test_insert_restore_export_delete_and_errors(tmp_path, monkeypatch):
    from cas.actions import Action
    from cas.pipeline.scripted import two_step_llm
    from cas.web import checks
    from cas.web.app import create_app

    def check_program(domain, actions, initial_state=()):
        held = False
        out = []
        for i, a in enumerate(actions):
            if a.name == "grab":
                held = True
            needs = a.name == "deliver" and not held
            out.append({"index": i, "action": a, "status": "needs_steps" if needs else "ok",
                        "implied": [Action("grab", (a.args[0],))] if needs else [],
                        "reason": "needs <b>(holding soda)</b>" if needs else ""})
        return out

    monkeypatch.setattr(checks, "_pddl_checker", lambda: check_program)
    llm = two_step_llm("soda", "deliver(soda, user)\nwait()\nsay(\"<img src=x onerror=window.__xss=1>\")")
    # `+fetch` would take the soda before the delivery itself; the implied step is inserted by hand here
    with serve(create_app(model="default+fetch=off", llm=llm, db_path=tmp_path / "e.db")) as url, \
            browser_page(tmp_path / "profile") as page:
        page.goto(url + "/")
        page.wait_for_selector("body[data-ready=true]", timeout=30_000)
        page.fill("#command", "Give me the soda")
        page.click("#translate")
        page.wait_for_selector('#checks li[data-index="1"]', timeout=60_000)
        assert page.evaluate("window.casEditor.actions()") == [
            {"name": "deliver", "args": ["soda", "user"]}, {"name": "say", "args": ["<img src=x onerror=window.__xss=1>"]}]
        first = page.locator('#checks li[data-index="0"]')
        assert first.get_attribute("data-status") == "needs_steps"
        assert "needs <b>(holding soda)</b>" in first.inner_text()  # the reason, as text
        assert "implied: grab soda" in first.inner_text()  # in the blocks' words

        # one click inserts the implied steps before the step
        first.locator("button.insert-implied").click()
        page.wait_for_function("() => window.casEditor.actions().length === 3")
        assert [a["name"] for a in page.evaluate("window.casEditor.actions()")] == ["grab", "deliver", "say"]
        page.wait_for_function("() => document.querySelectorAll('#checks li[data-status=\"ok\"]').length === 3")

        # the removed action is listed with its reason and restored with one click, where the model had it
        removed = page.locator("#removed li")
        assert "wait()" in removed.inner_text() and "extraneous" in removed.inner_text()
        removed.locator("button.restore").click()
        page.wait_for_function("() => window.casEditor.actions().length === 4")
        assert [a["name"] for a in page.evaluate("window.casEditor.actions()")] == ["grab", "deliver", "wait", "say"]

        # a selected block goes with the Delete key
        wait_id = page.evaluate("window.casEditor.blockIds()[2]")
        for _ in range(10):  # the stack may still be moving after the restore: click until the wait block is the one selected
            box = page.evaluate("""(id) => { const r = window.casEditor.workspace.getBlockById(id).pathObject.svgPath
                .getBoundingClientRect(); return {x: r.x + 8, y: r.y + r.height / 2}; }""", wait_id)
            page.mouse.click(box["x"], box["y"])
            if page.evaluate("(id) => Blockly.common.getSelected()?.id === id", wait_id):
                break
            page.wait_for_timeout(300)
        assert page.evaluate("(id) => Blockly.common.getSelected()?.id === id", wait_id)
        page.keyboard.press("Delete")
        page.wait_for_function("() => window.casEditor.actions().length === 3")
        assert [a["name"] for a in page.evaluate("window.casEditor.actions()")] == ["grab", "deliver", "say"]

        # export shows the program as text
        page.click("button.export[data-format=pddl]")
        try:  # a shared machine can be slow; if it never comes, say what the page shows instead
            page.wait_for_selector("#export-out:has-text('(deliver soda user)')", timeout=60_000)
        except Exception as exc:
            raise AssertionError(f"no PDDL export shown; the page's error line: {page.inner_text('#error')!r}, "
                                 f"the export box: {page.inner_text('#export-out')!r}") from exc
        assert '(say)  ; speech: "<img src=x onerror=window.__xss=1>"' in page.inner_text("#export-out")
        page.click("button.export[data-format=isl]")
        page.wait_for_selector("#export-out:has-text('endmodule')", timeout=60_000)

        # save, then delete from the list
        page.click("#save")
        page.wait_for_selector("#programs li[data-id] button.open")
        assert page.evaluate("window.casEditor.state().edits") == 0
        page.click("#programs li[data-id] button.delete")
        page.wait_for_selector("#programs li.muted")

        # a server error comes back as JSON and is shown as text
        page.evaluate("document.getElementById('command').removeAttribute('required')")
        page.fill("#command", "   ")
        page.click("#translate")
        page.wait_for_selector("#error:visible")
        assert page.inner_text("#error") == "the command is empty"
        assert page.evaluate("window.__xss") is None
