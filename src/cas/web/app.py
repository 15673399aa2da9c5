"""The editor's HTTP API and page (FastAPI): thin routes over the library, nothing else.

Routes (all JSON unless noted; the OpenAPI schema is at /openapi.json; no /docs page, whose Swagger UI
would load from a CDN and so not work offline):
    GET  /                          the editor page
    GET  /api/domain                the served domain: actions by kind, each parameter's fitting entities by type
    POST /api/translate             run the pipeline on a command (and check its result)
    POST /api/check                 check a program against the domain (and its command), with the states
    POST /api/export                an unsaved program as json, pddl or isl (text)
    GET  /api/programs              the served domain's saved programs, newest first
    POST /api/programs              save a new program with its edit history
    GET  /api/programs/{id}         one saved program (with its history when ?history=true)
    PUT  /api/programs/{id}         save a new version, appending its edits (409 if another save came first)
    DELETE /api/programs/{id}       delete a program and its history
    GET  /api/programs/{id}/export/{fmt}   a saved program as a download

Why it is safe to run on a laptop: it binds to localhost unless told otherwise (the CLI warns), it answers
only Host headers that cannot be rebound and, off loopback, only holders of its token (`cas.web.exposure`), bodies
over MAX_BODY_BYTES are refused before they are read, every field has a length limit, no route takes a
file path from the client, and every error is JSON `{"detail": message}`, which the page shows as text.
"""

from __future__ import annotations

import logging
import threading
from collections.abc import Iterable
from pathlib import Path
from typing import Annotated, Literal

from fastapi import FastAPI, Request
from fastapi import Path as PathParam
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response
from fastapi.staticfiles import StaticFiles
from pydantic import BaseModel, ConfigDict, Field, StringConstraints

from cas.actions import Action
from cas.domain.load import load_domain
from cas.domain.model import ANY, Domain, Parameter
from cas.errors import BackendError, BadInputError, CasError, DatabaseError
from cas.pipeline.unknown import unknown_warning
from cas.web import store
from cas.web.checks import check_actions
from cas.web.export import FORMATS, export_program
from cas.web.exposure import ExposureCheck

log = logging.getLogger(__name__)

MAX_BODY_BYTES = 512 * 1024
MAX_STEPS = 64
MAX_EDITS = 500
STATIC_DIR = Path(__file__).parent / "static"
# Blockly: the copy built into the package (tools/vendor_blockly.py, run by bin/setup and when a wheel is
# built), else, in a development checkout that has not run it, the npm package itself.
VENDORED_BLOCKLY = STATIC_DIR / "vendor" / "blockly"
NPM_BLOCKLY = Path(__file__).parent / "node_modules" / "blockly"
BLOCKLY_DIR = VENDORED_BLOCKLY if (VENDORED_BLOCKLY / "blockly.min.js").is_file() else NPM_BLOCKLY

Name = Annotated[str, StringConstraints(min_length=1, max_length=64, pattern=r"^[A-Za-z_][A-Za-z0-9_]*$")]
Arg = Annotated[str, StringConstraints(max_length=300)]
Short = Annotated[str, StringConstraints(max_length=500)]
ProgramId = Annotated[int, PathParam(ge=1, le=2**62)]


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


class ActionIn(_Body):
    name: Name
    args: list[Arg] = Field(default_factory=list, max_length=8)

    def to_action(self) -> Action:
        return Action(self.name, tuple(self.args))


class RemovedIn(_Body):
    text: Short
    reason: Short
    action: ActionIn | None = None
    at: int | None = Field(default=None, ge=0, le=10_000)  # kept actions before it in the model's output


class EditIn(_Body):
    kind: Annotated[str, StringConstraints(max_length=32)] = "edit"
    actions: list[ActionIn] = Field(max_length=MAX_STEPS)


class TranslateIn(_Body):
    command: Annotated[str, StringConstraints(max_length=2000)]


class ProgramIn(_Body):
    actions: list[ActionIn] = Field(max_length=MAX_STEPS)


class CheckIn(ProgramIn):
    # The command the program is for: with it, the check also says whether the program does what it
    # asks (optional, so a client that sends only the actions still works).
    command: Annotated[str, StringConstraints(max_length=2000)] = ""


class ExportIn(ProgramIn):
    format: Literal["json", "pddl", "isl"]
    command: Annotated[str, StringConstraints(max_length=2000)] = ""
    name: Annotated[str, StringConstraints(max_length=200)] = ""


class SaveIn(ProgramIn):
    command: Annotated[str, StringConstraints(max_length=2000)]
    name: Annotated[str, StringConstraints(max_length=200)] | None = None
    proposed: list[ActionIn] = Field(default_factory=list, max_length=MAX_STEPS)
    removed: list[RemovedIn] = Field(default_factory=list, max_length=MAX_STEPS)
    provenance: list[list[Arg]] = Field(default_factory=list, max_length=MAX_STEPS)
    model: Annotated[str, StringConstraints(max_length=512)] = ""
    edits: list[EditIn] = Field(default_factory=list, max_length=MAX_EDITS)


class UpdateIn(ProgramIn):
    name: Annotated[str, StringConstraints(max_length=200)] | None = None
    edits: list[EditIn] = Field(default_factory=list, max_length=MAX_EDITS)
    version: int = Field(ge=1, le=2**62)  # the version the edit started from (stale: 409, nothing saved)


class BodyLimit:
    """ASGI middleware: refuse request bodies over `limit` bytes (declared or streamed) with 413.

    A body is small by design (a program, a command), so it is read up to the limit here and replayed
    to the app; a chunked body without Content-Length cannot slip past.
    """

    def __init__(self, app, limit: int = MAX_BODY_BYTES):
        self.app, self.limit = app, limit

    async def __call__(self, scope, receive, send):
        if scope["type"] != "http":
            return await self.app(scope, receive, send)
        for key, value in scope.get("headers", []):
            if key == b"content-length" and (not value.isdigit() or int(value) > self.limit):
                return await _too_large(self.limit, scope, send)
        body, more = b"", True
        while more:
            message = await receive()
            if message["type"] != "http.request":
                return  # the client went away
            body += message.get("body", b"")
            more = message.get("more_body", False)
            if len(body) > self.limit:
                return await _too_large(self.limit, scope, send)
        replayed = False

        async def replay():
            nonlocal replayed
            if not replayed:
                replayed = True
                return {"type": "http.request", "body": body, "more_body": False}
            return await receive()

        await self.app(scope, replay, send)


async def _too_large(limit: int, scope, send) -> None:
    response = JSONResponse({"detail": f"request body too large (limit {limit} bytes)"}, status_code=413)
    await response(scope, None, send)  # type: ignore[arg-type]  # a response never reads the request


class Editor:
    """What the routes share: the domain, the database and one pipeline (one loaded model) per process."""

    def __init__(self, domain: Domain, model: str = "default", db_path=None, llm=None):
        self.domain, self.model_spec, self.db_path = domain, model, db_path
        self._llm = llm
        self._pipeline = None
        self._lock = threading.Lock()  # one translation at a time: the embedded model is one llama.cpp context
        self._check_lock = threading.Lock()  # one check at a time: a planner search is CPU-bound

    def pipeline(self):
        """The model spec's pipeline in the editor's domain, as `cas translate` builds it (`default`: the
        domain's default model with its adapter, mode and example pool)."""
        from cas.datasets.pools import pipeline_from_spec

        if self._pipeline is None:
            self._pipeline = pipeline_from_spec(self.domain, self.model_spec, llm=self._llm, db_path=self.db_path)
            self._llm = self._pipeline.llm
        return self._pipeline

    def translate(self, command: str) -> dict:
        with self._lock:
            result = self.pipeline().translate(command)
        out = result.to_dict()
        out["check"] = self.check(result.actions, result.command)
        out["unknown_warning"] = unknown_warning(self.domain.name, result.unknown_words) if result.unknown_words else ""
        return out

    def check(self, actions: list[Action], command: str = "") -> dict:
        with self._check_lock:
            return check_actions(self.domain, actions, command=command)


def domain_view(domain: Domain) -> dict:
    """The served domain as the page needs it: every action with its palette kind (the kinds in palette
    order), each parameter with its fitting entities, and those grouped by type for the dropdowns."""
    return {
        "name": domain.name,
        "description": domain.description,
        "entities": [{"name": e.name, "type": e.type, "types": list(e.types)} for e in domain.entities.values()],
        "kinds": domain.palette_kinds(),
        "actions": [
            {
                "name": a.name,
                "description": a.description,
                "kind": a.palette_kind,
                "keywords": list(a.keywords),
                "params": [_param_view(domain, p) for p in a.params],
            }
            for a in domain.actions.values()
        ],
    }


def _param_view(domain: Domain, param: Parameter) -> dict:
    candidates = [] if param.is_text else domain.candidates(param)
    return {"name": param.name, "types": list(param.types), "text": param.is_text, "optional": param.optional,
            "candidates": candidates, "groups": entity_groups(domain, param, candidates)}


def entity_groups(domain: Domain, param: Parameter, candidates: list[str]) -> list[dict]:
    """A parameter's fitting entities grouped by type, for its dropdown: each entity under the first of its
    own types through which it fits (a cup is a `container` for `put_in`'s second parameter and an `item`
    for `grab`), the groups in the order their first entity has in the domain."""
    groups: dict[str, list[str]] = {}
    for name in candidates:
        entity = domain.entities[name]
        fitting = [t for t in entity.types if ANY in param.types or any(p in domain.ancestors(t) for p in param.types)]
        groups.setdefault(fitting[0] if fitting else entity.type, []).append(name)
    return [{"type": t, "entities": names} for t, names in groups.items()]


def _domain_of(saved: dict, served: Domain) -> Domain:
    """The domain a saved program belongs to: the served one, or the built-in domain of that name, so a
    program saved from another editor exports in its own actions and PDDL, never in the served domain's."""
    if saved["domain"] == served.name:
        return served
    try:
        return load_domain(saved["domain"])
    except CasError:
        raise BadInputError(f"program #{saved['id']} belongs to the domain '{saved['domain']}', not '{served.name}': "
                            f"export it from an editor of that domain (cas serve --domain ...)") from None


def create_app(domain: str | Domain = "home", model: str = "default", db_path=None, llm=None,
               allowed_hosts: Iterable[str] = (), token: str | None = None) -> FastAPI:
    """The editor app for one domain and one model; `llm` injects a ready backend (tests).

    Every request's Host header must be an IP address, `localhost` or one of `allowed_hosts`, so a web
    page cannot reach the editor through DNS rebinding; with `token`, a request must also carry it (the
    `?token=` query, which sets a cookie, or that cookie). `cas.web.exposure` says why.
    """
    dom = domain if isinstance(domain, Domain) else load_domain(domain)
    editor = Editor(dom, model, db_path, llm)
    app = FastAPI(title="CAS editor", version="0.1.0", docs_url=None, redoc_url=None,
                  description="Say a household command, see it as blocks, refine, check, save and export.")
    app.state.editor = editor

    @app.exception_handler(store.NotFoundError)
    async def _not_found(_req: Request, exc: store.NotFoundError):
        return JSONResponse({"detail": str(exc)}, status_code=404)

    @app.exception_handler(store.VersionConflictError)
    async def _conflict(_req: Request, exc: store.VersionConflictError):
        return JSONResponse({"detail": str(exc)}, status_code=409)

    @app.exception_handler(BackendError)
    async def _backend(_req: Request, exc: BackendError):
        return JSONResponse({"detail": str(exc)}, status_code=503)

    @app.exception_handler(DatabaseError)
    async def _database(_req: Request, exc: DatabaseError):
        return JSONResponse({"detail": str(exc)}, status_code=503)  # the file, not the request, is at fault

    @app.exception_handler(CasError)
    async def _cas(_req: Request, exc: CasError):
        return JSONResponse({"detail": str(exc)}, status_code=400)

    @app.exception_handler(RequestValidationError)
    async def _invalid(_req: Request, exc: RequestValidationError):
        errors = [{"loc": [str(p) for p in e.get("loc", ())], "msg": str(e.get("msg", ""))} for e in exc.errors()]
        first = errors[0] if errors else {"loc": [], "msg": "invalid request"}
        where = ".".join(p for p in first["loc"] if p != "body") or "body"
        return JSONResponse({"detail": f"bad request: {where}: {first['msg']}", "errors": errors}, status_code=422)

    @app.exception_handler(Exception)
    async def _internal(req: Request, exc: Exception):
        # A bug, not a user's mistake: the client gets the type only, the log gets the traceback.
        log.error("internal error on %s %s", req.method, req.url.path, exc_info=exc)
        return JSONResponse({"detail": f"internal error: {type(exc).__name__}"}, status_code=500)

    @app.get("/", include_in_schema=False)
    def page() -> FileResponse:
        return FileResponse(STATIC_DIR / "index.html", headers=_PAGE_HEADERS)

    app.mount("/static", StaticFiles(directory=STATIC_DIR), name="static")
    if BLOCKLY_DIR.is_dir():
        app.mount("/vendor/blockly", StaticFiles(directory=BLOCKLY_DIR), name="blockly")
    else:
        @app.get("/vendor/blockly/{rest:path}", include_in_schema=False)
        def no_blockly(rest: str):
            return JSONResponse({"detail": "the block library is not installed: run bin/setup "
                                 "(npm ci in src/cas/web, then python tools/vendor_blockly.py)"}, status_code=503)

    @app.get("/api/domain")
    def get_domain() -> dict:
        """The served domain: actions (palette), parameters with their fitting entities, model spec."""
        return {**domain_view(editor.domain), "model": editor.model_spec}

    @app.post("/api/translate")
    def translate(body: TranslateIn) -> dict:
        """Run the pipeline on a command: entities, actions, removed actions, provenance and a check."""
        return editor.translate(body.command)

    @app.post("/api/check")
    def check(body: CheckIn) -> dict:
        """Check each step (ok, needs_steps with the implied steps, or impossible with the reason, in plain
        words), the program against its command (flags, a summary), and the state after each step."""
        return editor.check([a.to_action() for a in body.actions], body.command)

    @app.post("/api/export")
    def export(body: ExportIn) -> Response:
        """An unsaved program as JSON, PDDL plan lines or an ISL chain automaton."""
        text = export_program(editor.domain, [a.to_action() for a in body.actions], body.format, body.command,
                              body.name)
        return Response(text, media_type=FORMATS[body.format][0] + "; charset=utf-8")

    @app.get("/api/programs")
    def programs() -> list[dict]:
        """The served domain's saved programs, most recently saved first (another domain's programs
        belong to an editor of that domain)."""
        return store.list_programs(editor.db_path, domain=editor.domain.name)

    @app.post("/api/programs", status_code=201)
    def save(body: SaveIn) -> dict:
        """Save a new program: the command, what the pipeline proposed, the edits, the final program."""
        return store.create_program(
            command=body.command, domain=editor.domain.name,
            proposed=[a.to_action() for a in body.proposed], actions=[a.to_action() for a in body.actions],
            name=body.name, model=body.model, removed=[r.model_dump(exclude_none=True) for r in body.removed],
            provenance=body.provenance, edits=[e.model_dump() for e in body.edits], db_path=editor.db_path)

    @app.get("/api/programs/{program_id}")
    def program(program_id: ProgramId, history: bool = False) -> dict:
        return store.get_program(program_id, editor.db_path, with_history=history)

    @app.put("/api/programs/{program_id}")
    def update(program_id: ProgramId, body: UpdateIn) -> dict:
        """Save a new version of a program; its edits since the last save join its history. `version` is
        the one the edit started from: when another save came first, 409 and nothing is saved."""
        return store.update_program(program_id, [a.to_action() for a in body.actions], name=body.name,
                                    edits=[e.model_dump() for e in body.edits], version=body.version,
                                    domain=editor.domain.name, db_path=editor.db_path)

    @app.delete("/api/programs/{program_id}", status_code=204)
    def delete(program_id: ProgramId) -> Response:
        store.delete_program(program_id, editor.db_path)
        return Response(status_code=204)

    @app.get("/api/programs/{program_id}/export/{fmt}")
    def export_saved(program_id: ProgramId, fmt: Literal["json", "pddl", "isl"]) -> Response:
        """A saved program as a file download (the file name comes from the id, never from the client)."""
        saved = store.get_program(program_id, editor.db_path)
        actions = [Action.from_dict(a) for a in saved["actions"]]
        text = export_program(_domain_of(saved, editor.domain), actions, fmt, saved["command"], saved["name"])
        media, ext = FORMATS[fmt]
        return Response(text, media_type=media + "; charset=utf-8",
                        headers={"Content-Disposition": f'attachment; filename="program-{program_id}.{ext}"'})

    app.add_middleware(BodyLimit, limit=MAX_BODY_BYTES)
    app.add_middleware(ExposureCheck, allowed_hosts=allowed_hosts, token=token)  # outermost: before anything runs
    return app


# The page loads scripts only from this server; no inline scripts, no framing.
_PAGE_HEADERS = {
    "Content-Security-Policy": "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
                               "img-src 'self' data: blob:; media-src 'self' data:; frame-ancestors 'none'",
    "X-Content-Type-Options": "nosniff",
    "Cache-Control": "no-store",
}

