"""``python -m dvpp``: the dvpp command line."""

from dvpp.cli import main

main()
