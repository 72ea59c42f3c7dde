"""The ``mirosot`` console command: the only place that parses arguments."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from mirosot_sim.cli import compare, match, render, scene, tournament, verify, watch
from mirosot_sim.config import ConfigError


class UsageError(Exception):
    """A bad command line: reported on one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # one line, no usage dump
        raise UsageError(f"{self.prog}: {message} (see --help)")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="mirosot",
        description="mirosot-sim: a pymunk MiroSot robot-soccer simulator.",
        epilog=(
            "Run 'mirosot COMMAND --help' for the options of each command.\n\n"
            "environment:\n"
            "  MIROSOT_NUMPY=1  run the numpy reference code instead of the numba-compiled\n"
            "                   planner, controller and physics kernels (about 2x slower)"
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = parser.add_subparsers(title="commands", metavar="COMMAND", parser_class=_Parser)
    match.add_parser(sub)
    scene.add_parser(sub)
    render.add_parser(sub)
    watch.add_parser(sub)
    verify.add_parser(sub)
    compare.add_parser(sub)
    tournament.add_parser(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        if not hasattr(args, "run"):
            parser.print_help()
            return 2
        return args.run(args)
    except UsageError as exc:
        print(str(exc), file=sys.stderr)
        return 2
    except verify.CannotVerify as exc:
        print(f"mirosot: {exc}", file=sys.stderr)
        return 2
    except (ConfigError, ValueError, OSError) as exc:  # bad input, unreadable or unwritable
        print(f"mirosot: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("mirosot: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
