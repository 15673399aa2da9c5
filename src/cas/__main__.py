"""`python -m cas`: the same command line as the `cas` script."""

from cas.cli import main

main()
