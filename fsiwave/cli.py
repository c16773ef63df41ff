"""Command-line entry point: ``fsiwave tank | theory | rao``.

Each sub-command lives in ``fsiwave.commands.<name>`` as two functions,
``add_arguments(parser)`` and ``run(args) -> int``, imported lazily so that
``fsiwave --help`` stays fast. Any :class:`fsiwave.errors.FsiwaveError` or
``ValueError`` reaching this level is printed as ``error: ...`` with exit code 2.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys

from fsiwave import __version__

COMMANDS = {
    "tank": "run an SPH wave tank (pedal or paddle) from a TOML scene; default: a 2D pedal tank",
    "theory": "linear pedal-wavemaker theory: gain, phase and orbit shapes",
    "rao": "sweep wave periods and compute heave/pitch RAOs of a hull",
}


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # argparse's own exit code for bad arguments is already 2
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    """The full argument parser with every sub-command registered."""
    parser = _Parser(prog="fsiwave", description="fsiwave: SPH wave tanks with floating bodies, guided by linear wave theory")
    parser.add_argument("--version", action="version", version=f"fsiwave {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name, help_text in COMMANDS.items():
        module = _command_module(name)
        command_parser = sub.add_parser(name, help=help_text, description=help_text)
        if module is not None:
            module.add_arguments(command_parser)
    return parser


def _command_module(name: str):
    try:
        return importlib.import_module(f"fsiwave.commands.{name}")
    except ModuleNotFoundError as exc:
        if exc.name == f"fsiwave.commands.{name}":
            return None
        raise


def main(argv: list[str] | None = None) -> int:
    """Parse ``argv`` (default ``sys.argv[1:]``), run the sub-command, return its exit code."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    module = _command_module(args.command)
    if module is None:
        print(f"fsiwave {args.command}: not built yet in this version", file=sys.stderr)
        return 2
    from fsiwave.errors import FsiwaveError

    try:
        return int(module.run(args) or 0)
    except (FsiwaveError, ValueError) as exc:
        print(f"fsiwave {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"fsiwave {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader of the output went away (e.g. `| head`): silence the rest instead of a traceback
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
