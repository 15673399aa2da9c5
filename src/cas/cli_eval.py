"""Commands of this part of the project (filled in by its issue)."""

import typer


def register(app: typer.Typer) -> None:
    """Add this module's commands to the `cas` app."""
