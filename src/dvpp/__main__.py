"""``python -m dvpp`` and the ``dvpp`` script: the dvpp command line.

The SIGINT / SIGTERM handler (dvpp.interrupt) is installed before the command line and its
heavy dependencies are imported, so that a signal during start-up gives one line and exit code
130 / 143, never a KeyboardInterrupt traceback.
"""

import sys

from dvpp import interrupt


def main():
    interrupt.install()
    try:
        from dvpp.cli import main as cli_main

        cli_main()
    except interrupt.Interrupted as exc:
        interrupt.exit_before_any_result(exc)
    except Exception as exc:  # a signal turned into an extension's ImportError
        interrupt.exit_if_caused_by_signal(exc)
        raise
    return 0


if __name__ == "__main__":
    sys.exit(main())
