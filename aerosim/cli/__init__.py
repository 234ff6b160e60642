"""The ``aerosim`` command: one thin subcommand per job, over the public API.

One module per command group (:mod:`.flightdata`, :mod:`.model`, :mod:`.identify`, :mod:`.replay`,
:mod:`.world`, :mod:`.study`), each registering its subcommands; this module holds what they all
go through:

* **staged output** (:mod:`.staging`): a command writes into a staging folder beside ``--out``,
  renamed into place only when the command has finished, ``summary.json`` included; on an error or
  a signal the staging folder is removed and ``--out`` is as it was;
* **one error boundary** (:func:`main`): bad input (:class:`~aerosim.errors.AerosimError`, a bad
  number, a file the system refuses) gives one line on stderr and exit code 2, Ctrl-C or SIGTERM
  one line and 130 (143); anything else is a bug in aerosim: one line and exit code 1. ``--debug``
  shows the traceback instead.
"""

from __future__ import annotations

import argparse
import math
import os
import signal
import sys
import time
from pathlib import Path

from ..errors import AerosimError
from . import flightdata, identify, model, replay, study, world
from .common import Parser
from .staging import StagedOutput

#: Exit codes.
OK, BUG, BAD_INPUT, INTERRUPTED, TERMINATED = 0, 1, 2, 130, 143


class Terminated(BaseException):
    """SIGTERM, raised in the main thread so that the staging folder is removed as for Ctrl-C."""


def _version() -> str:
    from .. import __version__

    return __version__


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog="aerosim",
        description="Identify, validate and diagnose the structured aerodynamic model of a "
                    "re-entry test vehicle, with JSBSim.")
    parser.add_argument("--version", action="version", version=f"aerosim {_version()}")
    parser.add_argument("--debug", action="store_true", help="show the traceback of an error")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND", parser_class=Parser)
    for group in (model, flightdata, identify, replay, study, world):
        group.register(sub)
    for p in _leaves(parser):
        p.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                       help="show the traceback of an error")
    return parser


def _leaves(parser: argparse.ArgumentParser):
    """The parsers of every (sub)command that runs something."""
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    if not subs:
        yield parser
        return
    for p in dict.fromkeys(subs[0].choices.values()):
        yield from _leaves(p)


def _inputs(args) -> list[Path]:
    """Every path argument but ``--out``: what the command reads (``--out`` must not hold them)."""
    found = []
    for key, value in vars(args).items():
        if key == "out":
            continue
        for v in value if isinstance(value, list) else [value]:
            if isinstance(v, Path):
                found.append(v)
    if getattr(args, "aircraft", "absent") is None:
        from .common import default_aircraft

        found.append(default_aircraft())
    return found


def _relabel(obj, staging: str, final: str):
    """``obj`` (a summary) with the staging folder's path replaced by the final ``--out`` and
    non-finite numbers (a channel that never moved has no TIC) as null, which JSON can hold."""
    if isinstance(obj, str):
        return obj.replace(staging, final)
    if isinstance(obj, dict):
        return {k: _relabel(v, staging, final) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_relabel(v, staging, final) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def _one_line(exc: BaseException) -> str:
    """The message of an error as one line (the file and the system's reason for an OSError)."""
    if isinstance(exc, OSError) and exc.strerror:
        where = exc.filename if exc.filename is not None else ""
        return f"{where}: {exc.strerror}" if where else exc.strerror
    text = " ".join(str(exc).split())
    return text or type(exc).__name__


def _run(args) -> dict | None:
    """The command, its output staged; returns the summary (None for a command without --out)."""
    out = getattr(args, "out", None)
    start = time.perf_counter()
    if out is None:
        return args.func(args)
    final = Path(out)
    with StagedOutput(final, force=getattr(args, "force", False), inputs=_inputs(args)) as stage:
        args.out, args.final_out = stage.path, final
        summary = args.func(args)
        summary["wall_time_s"] = round(time.perf_counter() - start, 3)
        summary = _relabel(summary, str(stage.path), str(final))
        from ..fileio import atomic_write_json

        atomic_write_json(stage.path / "summary.json", summary)
        stage.commit()
    args.out = final
    return summary


def main(argv: list[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 success, 1 a bug, 2 bad input, 130 interrupted)."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:       # --help, --version, or a usage error (one line, printed)
        return int(exc.code or 0) if not isinstance(exc.code, str) else BAD_INPUT
    name = f"aerosim {args.command}"
    debug = getattr(args, "debug", False)
    previous = _on_signals()
    try:
        summary = _run(args)
    except KeyboardInterrupt:
        if debug:
            raise
        print(f"{name}: interrupted; {_left_as_it_was(args)}", file=sys.stderr)
        return INTERRUPTED
    except Terminated:
        print(f"{name}: terminated; {_left_as_it_was(args)}", file=sys.stderr)
        return TERMINATED
    except (AerosimError, OSError, ValueError, ArithmeticError) as exc:
        if debug:
            raise
        print(f"{name}: error: {_one_line(exc)}", file=sys.stderr)
        return BAD_INPUT
    except Exception as exc:  # a bug: say so in one line, the traceback with --debug
        if _SIGNALLED and not debug:
            # a Ctrl-C or SIGTERM that landed inside an extension module's import or an embedded
            # call surfaces as that code's own error ("ImportError: initialization failed")
            terminated = _SIGNALLED[-1] == signal.SIGTERM
            print(f"{name}: {'terminated' if terminated else 'interrupted'}; {_left_as_it_was(args)}",
                  file=sys.stderr)
            return TERMINATED if terminated else INTERRUPTED
        if debug:
            raise
        print(f"{name}: internal error: {type(exc).__name__}: {_one_line(exc)} "
              f"(rerun with --debug for the traceback, and please report it)", file=sys.stderr)
        return BUG
    finally:
        _restore_signals(previous)
    if summary is not None and getattr(args, "out", None) is not None:
        print(f"{name}: wrote {args.out}/ ({summary['wall_time_s']:.2f} s)")
    return OK


def console() -> None:
    """The ``aerosim`` command: :func:`main`, then exit with its code.

    After a Ctrl-C that :func:`main` handled, the process exits at once with 130: CPython can
    otherwise still re-raise the SIGINT on itself at interpreter exit (it remembers a
    KeyboardInterrupt that crossed an embedded evaluation, e.g. inside JSBSim's bindings), and the
    shell would see -2 instead of the documented 130.
    """
    code = main()
    if code == INTERRUPTED:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(code)
    sys.exit(code)


def _left_as_it_was(args) -> str:
    out = getattr(args, "final_out", None) or getattr(args, "out", None)
    return f"{out} left as it was" if out is not None else "nothing written"


#: The signals received during this run of :func:`main` (SIGINT, SIGTERM), in order.
_SIGNALLED: list[int] = []


def _on_signals():
    """SIGTERM raises :class:`Terminated`; SIGINT, where Python's own handler is set, still raises
    KeyboardInterrupt; both are remembered in :data:`_SIGNALLED`. Returns what to restore."""
    _SIGNALLED.clear()
    if not _main_thread():
        return None

    def on_term(signum, frame):
        _SIGNALLED.append(signum)
        raise Terminated()

    def on_int(signum, frame):
        _SIGNALLED.append(signum)
        signal.default_int_handler(signum, frame)

    previous = {signal.SIGTERM: signal.signal(signal.SIGTERM, on_term)}
    if signal.getsignal(signal.SIGINT) is signal.default_int_handler:
        previous[signal.SIGINT] = signal.signal(signal.SIGINT, on_int)
    return previous


def _restore_signals(previous) -> None:
    if previous is not None and _main_thread():
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


__all__ = ["main", "build_parser", "OK", "BUG", "BAD_INPUT", "INTERRUPTED", "TERMINATED"]

if __name__ == "__main__":
    sys.exit(main())
