"""``python -m hds`` runs the command line."""

from hds.cli import main

main()
