"""`cas serve`: the end-user editor as a local web app (FastAPI on uvicorn)."""

from __future__ import annotations

import typer

from cas.cli_common import handle_errors

LOCAL_HOSTS = ("127.0.0.1", "localhost", "::1")


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""
    app.command("serve")(serve)


def is_local(host: str) -> bool:
    return host in LOCAL_HOSTS or host.startswith("127.")


@handle_errors
def serve(
    host: str = typer.Option("127.0.0.1", "--host", help="Address to bind; anything but localhost exposes the editor."),
    port: int = typer.Option(8000, "--port", min=1, max=65535, help="TCP port."),
    domain: str = typer.Option("home", "--domain", "-d", help="Built-in domain name or path to a domain YAML file."),
    model: str = typer.Option("default", "--model", "-m", help="Model spec: default, smollm2, gemma3-270m, gguf:PATH, openai:M, anthropic:M, hf:ID."),
) -> None:
    """Serve the editor: type a command, refine the blocks, check, save, export. Open http://HOST:PORT/."""
    from cas.errors import BackendError

    try:
        import uvicorn

        from cas.web.app import create_app
    except ImportError as exc:
        raise BackendError(f"the editor needs the 'web' extra: pip install -e '.[web]' ({exc.name} is missing)") from None
    from cas.llm.registry import get_llm

    get_llm(model)  # a bad spec fails here, in one line, not at the first request
    app = create_app(domain=domain, model=model, allowed_hosts=list(LOCAL_HOSTS) if is_local(host) else None)
    if not is_local(host):
        typer.echo(f"cas: warning: serving on {host}, not localhost: anyone who can reach this address can use "
                   "the editor, the model and the saved programs (there is no login)", err=True)
    shown = f"[{host}]" if ":" in host else host
    typer.echo(f"cas: editor on http://{shown}:{port}/ (domain {app.state.editor.domain.name}, model {model}); "
               "Ctrl-C stops", err=True)
    uvicorn.run(app, host=host, port=port, log_level="warning")
