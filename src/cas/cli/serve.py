"""`cas serve`: the end-user editor as a local web app (FastAPI on uvicorn)."""

from __future__ import annotations

from typing import Annotated

import typer

from cas.cli.common import DomainOption, ModelOption, command
from cas.errors import BackendError

LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""
    command(app, "serve", serve)


def is_local(host: str) -> bool:
    return host in LOCAL_HOSTS or host.startswith("127.")


def serve(
    host: Annotated[str, typer.Option(
        "--host", help="Address to bind; anything but localhost exposes the editor.")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", min=1, max=65535, help="TCP port.")] = 8000,
    domain: DomainOption = "home",
    model: ModelOption = "default",
) -> None:
    """Serve the editor: type a command, refine the blocks, check, save, export. Open http://HOST:PORT/."""
    try:  # the optional 'web' extra: its absence is a user's fix, not a bug
        import fastapi  # noqa: F401
        import uvicorn
    except ImportError as exc:
        raise BackendError(f"the editor needs the 'web' extra: pip install -e '.[web]' ({exc.name} is missing)") from exc
    from cas.llm.registry import get_llm
    from cas.web.app import create_app

    get_llm(model)  # a bad spec fails here, in one line, not at the first request
    app = create_app(domain=domain, model=model, allowed_hosts=list(LOCAL_HOSTS) if is_local(host) else None)
    if not is_local(host):
        typer.echo(f"cas: warning: serving on {host}, not localhost: anyone who can reach this address can use "
                   "the editor, the model and the saved programs (there is no login)", err=True)
    shown = f"[{host}]" if ":" in host else host
    typer.echo(f"cas: editor on http://{shown}:{port}/ (domain {app.state.editor.domain.name}, model {model}); "
               "Ctrl-C stops", err=True)
    uvicorn.run(app, host=host, port=port, log_level="warning")
