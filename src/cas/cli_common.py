"""Helpers every CLI module shares: turning CasErrors into one-line messages, JSON output."""

from __future__ import annotations

import functools
import json
import sys
from collections.abc import Callable

import typer

from cas.errors import CasError


def handle_errors(fn: Callable) -> Callable:
    """Run a command; a CasError becomes `cas: message` on stderr and its exit code."""

    @functools.wraps(fn)
    def wrapper(*args, **kwargs):
        try:
            return fn(*args, **kwargs)
        except CasError as exc:
            typer.echo(f"cas: {exc}", err=True)
            raise typer.Exit(exc.exit_code) from None
        except KeyboardInterrupt:
            typer.echo("cas: interrupted", err=True)
            raise typer.Exit(130) from None

    return wrapper


def print_json(data) -> None:
    sys.stdout.write(json.dumps(data, ensure_ascii=False) + "\n")
    sys.stdout.flush()
