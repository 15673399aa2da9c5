"""The `cas` command line: one thin function per command over the library.

Sub-commands that belong to other parts of the project live in their own modules, each exposing
`register(app)`; errors a user can cause become one-line messages and exit codes here, nowhere else.
"""

from __future__ import annotations

import importlib

import typer

app = typer.Typer(add_completion=False, no_args_is_help=True, help="Natural-language commands to human-like robot action sequences.")

# Modules that add commands: each defines register(app: typer.Typer) -> None.
COMMAND_MODULES = ("cas.cli_translate", "cas.cli_data", "cas.cli_eval", "cas.cli_finetune", "cas.cli_serve")

for _name in COMMAND_MODULES:
    importlib.import_module(_name).register(app)


def main() -> None:
    app()


if __name__ == "__main__":
    main()
