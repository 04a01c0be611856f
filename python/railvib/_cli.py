"""The ``railvib`` command that ``pip install`` puts on the path: the same Rust program as
the ``railvib`` binary (``railvib::cli::main``), run inside the extension."""

import sys

from . import _native


def main() -> None:
    """Runs the command line with ``sys.argv`` and exits with its status (0; 2 for a usage
    error; 1 for a failed analysis or an invalid model)."""
    argv = ["railvib", *sys.argv[1:]]
    sys.stdout.flush()
    status = _native.cli(argv)
    sys.exit(status)


if __name__ == "__main__":
    main()
