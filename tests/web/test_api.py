"""Every route of the editor's API through FastAPI's TestClient: good bodies, bad bodies, limits."""

import json

import pytest

from cas.domain.load import load_domain
from cas.errors import DomainError
from cas.web import app as web_app
from cas.web import checks
from cas.web.app import MAX_BODY_BYTES, create_app
from tests.web.conftest import local_client, scripted_llm

SODA = [{"name": "move_to", "args": ["kitchen"]}, {"name": "grab", "args": ["soda"]},
        {"name": "deliver", "args": ["soda", "user"]}]


def _detail(response) -> str:
    body = response.json()
    assert isinstance(body["detail"], str) and body["detail"]
    return body["detail"]


# --- the page and its files --------------------------------------------------------------------------

def test_page_is_served_with_a_strict_content_policy(client):
    r = client.get("/")
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert "script-src 'self'" in r.headers["content-security-policy"]
    assert '/vendor/blockly/blockly.min.js' in r.text and "/static/app.js" in r.text
    assert client.get("/static/app.js").status_code == 200
    assert client.get("/static/style.css").status_code == 200


def test_blockly_is_served_from_node_modules_or_says_how_to_install_it(client, monkeypatch, db_path, tmp_path):
    if web_app.BLOCKLY_DIR.is_dir():
        r = client.get("/vendor/blockly/blockly.min.js")
        assert r.status_code == 200 and b"Blockly" in r.content[:2000]
        assert client.get("/vendor/blockly/media/1x1.gif").status_code == 200
    monkeypatch.setattr(web_app, "BLOCKLY_DIR", tmp_path / "absent")
    with local_client(create_app(llm=scripted_llm(), db_path=db_path)) as c:
        r = c.get("/vendor/blockly/blockly.min.js")
        assert r.status_code == 503 and "npm ci" in _detail(r)


@pytest.mark.parametrize("url", ["/static/../app.py", "/static/%2e%2e/app.py", "/vendor/blockly/../../app.py",
                                 "/vendor/blockly/%2e%2e/%2e%2e/store.py", "/static//etc/passwd"])
def test_no_file_outside_the_served_folders(client, url):
    r = client.get(url)
    assert r.status_code == 404
    assert b"import" not in r.content and b"root:" not in r.content


def test_unknown_route_and_method_answer_json(client):
    r = client.get("/api/nothing")
    assert r.status_code == 404 and _detail(r)
    r = client.patch("/api/programs")
    assert r.status_code == 405 and _detail(r)


def test_openapi_lists_exactly_the_api_and_no_route_takes_a_path(client):
    schema = client.get("/openapi.json").json()
    routes = {(path, method) for path, ops in schema["paths"].items() for method in ops}
    assert routes == {
        ("/api/domain", "get"), ("/api/translate", "post"), ("/api/check", "post"), ("/api/export", "post"),
        ("/api/programs", "get"), ("/api/programs", "post"), ("/api/programs/{program_id}", "get"),
        ("/api/programs/{program_id}", "put"), ("/api/programs/{program_id}", "delete"),
        ("/api/programs/{program_id}/export/{fmt}", "get"),
    }
    names = {p["name"] for ops in schema["paths"].values() for op in ops.values() for p in op.get("parameters", [])}
    for model in schema["components"]["schemas"].values():
        names |= set(model.get("properties", {}))
    assert names and not {n for n in names if any(w in n.lower() for w in ("path", "file", "dir", "url"))}


# --- domain -----------------------------------------------------------------------------------------

def test_domain_palette_is_derived_from_the_domain(client, home_domain):
    data = client.get("/api/domain").json()
    assert data["name"] == "home" and data["model"] == "default"
    assert [a["name"] for a in data["actions"]] == list(home_domain.actions)
    for action in data["actions"]:
        schema = home_domain.action(action["name"])
        assert [p["name"] for p in action["params"]] == [p.name for p in schema.params]
        for p, param in zip(action["params"], schema.params):
            assert p["text"] == param.is_text
            assert p["candidates"] == ([] if param.is_text else home_domain.candidates(param))
    grab = next(a for a in data["actions"] if a["name"] == "grab")
    assert "soda" in grab["params"][0]["candidates"] and "kitchen" not in grab["params"][0]["candidates"]


def test_another_domain_file_gives_another_palette(tmp_path, db_path):
    path = tmp_path / "tiny.yaml"
    path.write_text("name: tiny\ntypes: {thing: null}\nentities: {thing: [ball, cup]}\n"
                    "actions:\n  kick: {params: [{name: what, types: [thing]}]}\n"
                    "  shout: {params: [{name: words, types: [text]}]}\n")
    with local_client(create_app(str(path), llm=scripted_llm(), db_path=db_path)) as c:
        data = c.get("/api/domain").json()
    assert data["name"] == "tiny"
    assert [(a["name"], a["params"][0]["candidates"]) for a in data["actions"]] == [("kick", ["ball", "cup"]),
                                                                                    ("shout", [])]


def test_bad_domain_fails_at_creation():
    with pytest.raises(DomainError):
        create_app("/no/such/domain.yaml")


# --- translate ----------------------------------------------------------------------------------------

def test_translate_returns_blocks_removed_provenance_and_check(client, monkeypatch):
    monkeypatch.setattr(checks, "_pddl_checker", lambda: None)
    r = client.post("/api/translate", json={"command": "Bring me a soda from the kitchen"})
    assert r.status_code == 200, r.text
    data = r.json()
    assert data["actions"] == SODA
    assert data["provenance"][1] == ["soda"]
    assert [x["text"] for x in data["removed"]] == ["wait()", "grab(kitchen)"]
    assert data["removed"][0]["action"] == {"name": "wait", "args": []}
    assert data["check"]["engine"] == "domain"
    assert [s["status"] for s in data["check"]["steps"]] == ["ok", "ok", "ok"]
    assert data["unknown_words"] == [] and data["unknown_warning"] == ""
    # a command about something the home has no entity for gets a line that says so
    r = client.post("/api/translate", json={"command": "Bring me a soda and water the plants"})
    assert r.json()["unknown_words"] == ["plants"]
    assert r.json()["unknown_warning"].startswith("the home domain has no entity for 'plants'")


def test_translate_loads_the_model_once_and_reuses_it(monkeypatch, db_path):
    import cas.llm.registry as registry

    made = []

    def fake_get_llm(spec, **kw):
        made.append(spec)
        return scripted_llm()

    monkeypatch.setattr(registry, "get_llm", fake_get_llm)
    app = create_app(model="smollm2", db_path=db_path)
    with local_client(app) as c:
        assert made == []  # nothing loads before the first translation
        for command in ("Bring me a soda", "Go to the kitchen", "Bring me a soda"):
            assert c.post("/api/translate", json={"command": command}).status_code == 200
    assert made == ["smollm2"]
    assert app.state.editor.pipeline() is app.state.editor.pipeline()


@pytest.mark.parametrize("body, status", [
    ({}, 422),
    ({"command": 5}, 422),
    ({"command": None}, 422),
    ({"command": "hi", "extra": 1}, 422),
    ({"command": "x" * 2001}, 422),
    ({"command": "   "}, 400),
    ({"command": "y" * 700}, 400),
    (["command"], 422),
])
def test_translate_bad_bodies(client, body, status):
    r = client.post("/api/translate", json=body)
    assert r.status_code == status
    assert _detail(r)


def test_translate_not_json(client):
    r = client.post("/api/translate", content=b"command=hi", headers={"content-type": "application/x-www-form-urlencoded"})
    assert r.status_code == 422 and _detail(r)
    r = client.post("/api/translate", content=b"{not json", headers={"content-type": "application/json"})
    assert r.status_code == 422 and _detail(r)
    # a cross-site "simple" request (text/plain) cannot save anything
    r = client.post("/api/programs", content=b'{"command": "x", "actions": []}', headers={"content-type": "text/plain"})
    assert r.status_code == 422 and client.get("/api/programs").json() == []


def test_backend_errors_are_503_json(db_path):
    from cas.errors import BackendError
    from cas.llm.scripted import ScriptedLLM

    def broken(_prompt):
        raise BackendError("the model server is down")

    with local_client(create_app(llm=ScriptedLLM(broken), db_path=db_path), raise_server_exceptions=False) as c:
        r = c.post("/api/translate", json={"command": "Bring me a soda"})
    assert r.status_code == 503 and "down" in _detail(r)


@pytest.mark.model
def test_translate_with_the_real_embedded_model(db_path, home_domain):
    with local_client(create_app(model="default", db_path=db_path)) as c:
        r = c.post("/api/translate", json={"command": "Bring me a soda from the kitchen"})
    assert r.status_code == 200, r.text
    data = r.json()
    assert "@sha256:" in data["model"]  # the embedded GGUF, identified by its content
    from cas.actions import Action

    for a in data["actions"]:
        assert home_domain.check(Action.from_dict(a)) is None  # post-processing keeps only admissible steps
    assert len(data["check"]["steps"]) == len(data["actions"])


# --- check ------------------------------------------------------------------------------------------

def test_check_fallback_marks_impossible_with_reason(client, monkeypatch):
    monkeypatch.setattr(checks, "_pddl_checker", lambda: None)
    r = client.post("/api/check", json={"actions": [{"name": "grab", "args": ["kitchen"]},
                                                    {"name": "move_to", "args": ["kitchen"]},
                                                    {"name": "fly", "args": []}]})
    assert r.status_code == 200
    data = r.json()
    assert data["engine"] == "domain" and "whether each step is allowed" in data["note"]
    assert [s["status"] for s in data["steps"]] == ["impossible", "ok", "impossible"]
    # in plain words, the checker's own message kept as the detail
    assert data["steps"][0]["reason"] == "the kitchen is not something the robot can pick up"
    assert data["steps"][2]["reason"] == "the robot has no action called 'fly'"
    assert "not a item" in data["steps"][0]["detail"] and "unknown action" in data["steps"][2]["detail"]
    assert data["summary"]["status"] == "impossible" and data["states"] is None


def test_check_uses_the_pddl_checker_when_present(client, monkeypatch):
    from dataclasses import dataclass, field

    from cas.actions import Action

    @dataclass
    class StepCheck:
        index: int
        action: Action
        status: str
        implied: list = field(default_factory=list)
        reason: str = ""

    seen = {}

    def check_program(domain, actions, initial_state=()):
        seen["actions"] = actions
        return [StepCheck(0, actions[0], "needs_steps", [Action("move_to", ("kitchen",))], "not at the soda"),
                StepCheck(1, actions[1], "ok")]

    monkeypatch.setattr(checks, "_pddl_checker", lambda: check_program)
    r = client.post("/api/check", json={"actions": SODA[1:]})
    data = r.json()
    assert data["engine"] == "pddl"
    assert seen["actions"] == [Action("grab", ("soda",)), Action("deliver", ("soda", "user"))]
    assert data["steps"][0] == {"index": 0, "action": {"name": "grab", "args": ["soda"]}, "status": "needs_steps",
                                "implied": [{"name": "move_to", "args": ["kitchen"]}], "reason": "not at the soda",
                                "detail": "not at the soda"}  # a checker that gives no cause keeps its words


def test_check_falls_back_when_the_pddl_checker_cannot_handle_the_domain(client, monkeypatch):
    def check_program(domain, actions, initial_state=()):
        raise DomainError("domain 'home' has no PDDL semantics")

    monkeypatch.setattr(checks, "_pddl_checker", lambda: check_program)
    data = client.post("/api/check", json={"actions": SODA}).json()
    assert data["engine"] == "domain" and "no PDDL semantics" in data["note"]
    assert [s["status"] for s in data["steps"]] == ["ok", "ok", "ok"]


def test_check_with_the_real_checker_when_installed(client, home_domain):
    pytest.importorskip("cas.sim.state", reason="the evaluation layer's check_program is not in this tree yet")
    data = client.post("/api/check", json={"actions": [{"name": "deliver", "args": ["soda", "user"]}]}).json()
    assert data["engine"] == "pddl"
    assert data["steps"][0]["status"] in ("needs_steps", "impossible")  # nothing held yet


@pytest.mark.parametrize("body", [
    {},
    {"actions": "grab(soda)"},
    {"actions": [{"name": "<script>", "args": []}]},
    {"actions": [{"name": "grab", "args": "soda"}]},
    {"actions": [{"name": "grab", "args": [{"x": 1}]}]},
    {"actions": [{"args": ["soda"]}]},
    {"actions": [{"name": "grab", "args": ["soda"], "why": 1}]},
    {"actions": [{"name": "grab", "args": ["s" * 301]}]},
    {"actions": [{"name": "grab", "args": ["soda"]}] * 65},
])
def test_check_bad_bodies(client, body):
    r = client.post("/api/check", json=body)
    assert r.status_code == 422 and _detail(r).startswith("bad request")


# --- export -------------------------------------------------------------------------------------------

def test_export_all_formats(client):
    body = {"actions": SODA + [{"name": "say", "args": ["Here you are"]}], "command": "Bring me a soda"}
    j = client.post("/api/export", json={**body, "format": "json"})
    assert j.status_code == 200 and j.headers["content-type"].startswith("application/json")
    assert json.loads(j.text)["actions"][3] == {"name": "say", "args": ["Here you are"]}
    p = client.post("/api/export", json={**body, "format": "pddl"}).text
    assert "(move_to kitchen)\n(grab soda)\n(deliver soda user)\n(say)  ; speech: \"Here you are\"" in p
    i = client.post("/api/export", json={**body, "format": "isl"}).text
    assert "import pddl.home" in i and "st: [0: init, 1: move_to_kitchen, 2: grab_soda" in i
    assert "[] 3 -> 4;" in i


@pytest.mark.parametrize("body", [{"actions": SODA, "format": "xml"}, {"actions": SODA}, {"format": "json"},
                                  {"actions": SODA, "format": "json", "path": "/tmp/x"}])
def test_export_bad_bodies(client, body):
    r = client.post("/api/export", json=body)
    assert r.status_code == 422 and _detail(r)


# --- programs -----------------------------------------------------------------------------------------

def _save(client, **over):
    body = {"command": "Bring me a soda", "proposed": SODA, "actions": SODA[:2], "name": "soda run",
            "removed": [{"text": "wait()", "reason": "extraneous", "action": {"name": "wait", "args": []}}],
            "provenance": [["kitchen"], ["soda"], ["soda", "me"]], "model": "scripted",
            "edits": [{"kind": "delete", "actions": SODA[:2]}]}
    body.update(over)
    return client.post("/api/programs", json=body)


def test_programs_crud_and_history(client):
    assert client.get("/api/programs").json() == []
    r = _save(client)
    assert r.status_code == 201, r.text
    saved = r.json()
    pid = saved["id"]
    assert saved["actions"] == SODA[:2] and saved["proposed"] == SODA and saved["domain"] == "home"
    listed = client.get("/api/programs").json()
    assert [(p["id"], p["name"], p["steps"]) for p in listed] == [(pid, "soda run", 2)]

    assert saved["version"] == 1
    r = client.put(f"/api/programs/{pid}", json={"actions": SODA, "name": "soda run 2", "version": 1,
                                                  "edits": [{"kind": "add", "actions": SODA}]})
    assert r.status_code == 200 and r.json()["actions"] == SODA and r.json()["name"] == "soda run 2"
    assert r.json()["version"] == 2

    full = client.get(f"/api/programs/{pid}", params={"history": "true"}).json()
    assert [h["kind"] for h in full["history"]] == ["proposed", "delete", "final", "add", "final"]
    assert [h["seq"] for h in full["history"]] == [0, 1, 2, 3, 4]
    assert full["history"][1]["actions"] == SODA[:2]
    assert full["removed"][0]["action"] == {"name": "wait", "args": []}
    assert "history" not in client.get(f"/api/programs/{pid}").json()

    second = _save(client, name=None, command="Go to the kitchen").json()
    assert second["name"] == "Go to the kitchen"
    assert [p["id"] for p in client.get("/api/programs").json()] == [second["id"], pid]

    assert client.delete(f"/api/programs/{pid}").status_code == 204
    assert client.get(f"/api/programs/{pid}").status_code == 404
    assert [p["id"] for p in client.get("/api/programs").json()] == [second["id"]]


def test_programs_are_stored_in_sqlite_and_survive_a_new_app(db_path):
    with local_client(create_app(llm=scripted_llm(), db_path=db_path)) as c:
        pid = _save(c).json()["id"]
    with local_client(create_app(llm=scripted_llm(), db_path=db_path)) as c:
        assert c.get(f"/api/programs/{pid}").json()["name"] == "soda run"
    assert db_path.exists()


@pytest.mark.parametrize("method, url, body, status", [
    ("get", "/api/programs/999", None, 404),
    ("put", "/api/programs/999", {"actions": SODA, "version": 1}, 404),
    ("delete", "/api/programs/999", None, 404),
    ("get", "/api/programs/0", None, 422),
    ("get", "/api/programs/-1", None, 422),
    ("get", "/api/programs/abc", None, 422),
    ("get", "/api/programs/99999999999999999999999", None, 422),
    ("get", "/api/programs/999/export/json", None, 404),
    ("get", "/api/programs/1/export/exe", None, 422),
])
def test_programs_bad_ids(client, method, url, body, status):
    r = client.request(method, url, json=body)
    assert r.status_code == status and _detail(r)


@pytest.mark.parametrize("over", [
    {"command": None}, {"actions": None}, {"actions": [{"name": "grab"}], "edits": "x"},
    {"edits": [{"kind": "k" * 33, "actions": []}]}, {"edits": [{"kind": "add", "actions": SODA}] * 501},
    {"name": "n" * 201}, {"removed": [{"text": "x"}]}, {"provenance": "kitchen"}, {"id": 5},
])
def test_save_bad_bodies(client, over):
    r = _save(client, **over)
    assert r.status_code == 422 and _detail(r)
    assert client.get("/api/programs").json() == []


def test_update_bad_body(client):
    pid = _save(client).json()["id"]
    r = client.put(f"/api/programs/{pid}", json={"actions": [{"name": "1grab", "args": []}]})
    assert r.status_code == 422
    r = client.put(f"/api/programs/{pid}", json={"name": "x"})
    assert r.status_code == 422


def test_a_save_from_a_stale_version_is_409_and_changes_nothing(client):
    """Two tabs opened version 1; the first saves (version 2); the second's save must not overwrite it."""
    pid = _save(client).json()["id"]
    first = client.put(f"/api/programs/{pid}", json={"actions": SODA[:1], "version": 1,
                                                      "edits": [{"kind": "delete", "actions": SODA[:1]}]})
    assert first.status_code == 200 and first.json()["version"] == 2
    before = client.get(f"/api/programs/{pid}", params={"history": "true"}).json()
    stale = client.put(f"/api/programs/{pid}", json={"actions": SODA, "version": 1, "name": "other tab",
                                                      "edits": [{"kind": "add", "actions": SODA}]})
    assert stale.status_code == 409
    assert "changed elsewhere" in _detail(stale) and "reload" in _detail(stale)
    assert client.get(f"/api/programs/{pid}", params={"history": "true"}).json() == before
    again = client.put(f"/api/programs/{pid}", json={"actions": SODA, "version": 2})  # from the newest: fine
    assert again.status_code == 200 and again.json()["version"] == 3
    missing = client.put(f"/api/programs/{pid}", json={"actions": SODA})  # no version: refused, not a blind write
    assert missing.status_code == 422 and "version" in _detail(missing)


def test_the_list_holds_the_served_domains_programs_only(client, db_path):
    from cas.web import store

    home = _save(client).json()["id"]
    other = store.create_program("Walk to the kitchen", "virtualhome", [{"name": "walk", "args": ["kitchen"]}],
                                 [{"name": "walk", "args": ["kitchen"]}], db_path=db_path)["id"]
    assert [p["id"] for p in client.get("/api/programs").json()] == [home]
    assert [p["id"] for p in store.list_programs(db_path)] == [other, home]  # the store still has both
    # another domain's program is not saved over from this editor
    r = client.put(f"/api/programs/{other}", json={"actions": [], "version": 1})
    assert r.status_code == 400 and "belongs to the domain 'virtualhome'" in _detail(r)
    assert store.get_program(other, db_path)["actions"] == [{"name": "walk", "args": ["kitchen"]}]


def test_a_removed_actions_place_is_saved_with_it(client):
    removed = [{"text": "wait()", "reason": "extraneous", "action": {"name": "wait", "args": []}, "at": 1}]
    pid = _save(client, removed=removed).json()["id"]
    assert client.get(f"/api/programs/{pid}").json()["removed"] == removed
    assert _save(client, removed=[{**removed[0], "at": -1}]).status_code == 422


def test_export_saved_program_as_a_download(client):
    pid = _save(client).json()["id"]
    for fmt, ext in (("json", "json"), ("pddl", "pddl"), ("isl", "isl")):
        r = client.get(f"/api/programs/{pid}/export/{fmt}")
        assert r.status_code == 200
        assert r.headers["content-disposition"] == f'attachment; filename="program-{pid}.{ext}"'
    assert "(grab soda)" in client.get(f"/api/programs/{pid}/export/pddl").text


# --- limits and hosts -----------------------------------------------------------------------------------

def test_request_bodies_over_the_limit_are_refused(client):
    big = json.dumps({"command": "x" * (MAX_BODY_BYTES + 10)})
    r = client.post("/api/translate", content=big, headers={"content-type": "application/json"})
    assert r.status_code == 413 and "too large" in _detail(r)

    def chunks():  # no Content-Length: streamed in pieces
        for _ in range(20):
            yield b" " * (MAX_BODY_BYTES // 10)

    r = client.post("/api/check", content=chunks(), headers={"content-type": "application/json"})
    assert r.status_code == 413 and "too large" in _detail(r)
    assert client.get("/api/programs").status_code == 200  # the server is fine afterwards


def test_domain_view_is_json_serialisable(home_domain):
    assert json.loads(json.dumps(web_app.domain_view(load_domain("home"))))["name"] == "home"


def test_unexpected_failures_are_json_without_internals(client, monkeypatch):
    from cas.web import store

    def boom(*a, **k):
        raise RuntimeError("secret /home/user/path")

    monkeypatch.setattr(store, "list_programs", boom)
    r = client.get("/api/programs")
    assert r.status_code == 500 and _detail(r) == "internal error: RuntimeError"


def test_unexpected_failures_are_logged_with_their_traceback(client, monkeypatch, caplog):
    from cas.web import store

    def boom(*a, **k):
        raise RuntimeError("secret /home/user/path")

    monkeypatch.setattr(store, "list_programs", boom)
    with caplog.at_level("ERROR", logger="cas.web.app"):
        assert client.get("/api/programs").status_code == 500
    [record] = [r for r in caplog.records if r.name == "cas.web.app"]
    assert "GET /api/programs" in record.getMessage() and record.exc_info[0] is RuntimeError


def test_a_saved_program_of_another_domain_exports_in_its_own_domain(client, db_path):
    from cas.web import store

    walk = [{"name": "walk", "args": ["kitchen"]}]
    other = store.create_program("Walk to the kitchen", "virtualhome", walk, walk, db_path=db_path)["id"]
    pddl = client.get(f"/api/programs/{other}/export/pddl")
    assert pddl.status_code == 200 and "(walk kitchen)" in pddl.text
    assert client.get(f"/api/programs/{other}/export/isl").text.startswith("# virtualhome program exported by CAS")
    gone = store.create_program("Do it", "no-such-domain", walk, walk, db_path=db_path)["id"]
    r = client.get(f"/api/programs/{gone}/export/json")
    assert r.status_code == 400 and "belongs to the domain 'no-such-domain', not 'home'" in _detail(r)
