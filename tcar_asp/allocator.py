"""The C allocator the process runs under: mimalloc preloaded, unless the setting says otherwise.

Why: an instruction's solve is mostly clingo preparing and grounding a few hundred
small rules into a fresh Control, and callgrind counted 44% of clingo's
instructions in glibc's malloc and free (thirteenth session).  Under mimalloc
(the ``cmeel-mimalloc`` wheel, MIT) the same warm solves take about a quarter less
time (docs/benchmarks.md).  An allocator replaces malloc only if the dynamic linker
loads it before the C library's, that is when the process starts, so the command
line re-executes itself once with the library in ``LD_PRELOAD``; the re-executed
process puts the user's ``LD_PRELOAD`` back at once, so the programs it starts get
the environment they would have had.  A program embedding tcar-asp starts itself
so (``tcar-asp allocator --path`` prints the library).

``TCAR_ASP_ALLOCATOR``: ``mimalloc`` (the default), ``system`` (the C library's
malloc, no re-execution), or the path of another malloc library (jemalloc, ...).
Only Linux's dynamic linker is driven; elsewhere the process runs as started.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Sequence

from .errors import ConfigError

SETTING = "TCAR_ASP_ALLOCATOR"
DEFAULT = "mimalloc"
SYSTEM = "system"
#: set in the re-executed process: the user's own ``LD_PRELOAD`` to put back, as "=VALUE" ("-": unset)
_RESTORE = "TCAR_ASP_PRELOAD_RESTORE"


def setting() -> str:
    return _named() or DEFAULT


def _named() -> str:
    """The allocator the user named ("" when none)."""
    return os.environ.get(SETTING, "").strip()


def library(choice: str | None = None) -> Path | None:
    """The shared library to preload for the setting (None: the system's malloc).

    mimalloc missing is an error only when asked for by name: by default it is a speed-up
    (a platform without the wheel runs under its own malloc), not a reason to refuse work.
    """
    named = choice is not None or bool(_named())
    choice = setting() if choice is None else choice
    if choice == SYSTEM:
        return None
    if choice == DEFAULT:
        found = _mimalloc()
        if found is None and named:
            raise ConfigError(f"{SETTING}=mimalloc but mimalloc is not installed (the cmeel-mimalloc "
                              f"package); reinstall tcar-asp or set {SETTING}=system")
        return found
    path = Path(choice).expanduser()
    if not path.is_file():
        raise ConfigError(f"{SETTING} names no file: {choice} (use mimalloc, system or a library's path)")
    return path.resolve()


#: where the cmeel-mimalloc wheel puts the library, under a site-packages folder (cmeel's prefix)
_CMEEL_LIBRARY = Path("cmeel.prefix", "lib", "libmimalloc.so")


def _mimalloc() -> Path | None:
    """libmimalloc.so from the cmeel-mimalloc wheel.

    Looked for in the import path's folders, not through ``importlib.metadata``: reading
    the installed packages' metadata takes 50 ms, paid by every command before it re-executes.
    """
    for entry in sys.path:
        path = Path(entry or ".") / _CMEEL_LIBRARY
        if path.is_file():
            return path
    return None


def loaded(path: Path) -> bool:
    """Whether this process has ``path`` mapped (it was preloaded, or loaded since)."""
    try:
        maps = Path("/proc/self/maps").read_text()
    except OSError:
        return False
    return str(path) in maps or str(path.resolve()) in maps


def start(argv: Sequence[str] | None = None) -> None:
    """Re-execute this process under the chosen allocator if it is not already; return if nothing to do.

    ``argv``: the command line to run again (default: the interpreter's own, ``sys.orig_argv``).
    In the re-executed process the user's ``LD_PRELOAD`` is restored before anything else runs.
    Nothing is done when the user preloads libraries and has not named an allocator, nor off
    Linux.  A library the dynamic linker cannot preload only makes it print a warning and run
    the process under the system's malloc (``tcar-asp allocator`` says "not loaded").
    """
    if _RESTORE in os.environ:
        _restore()
        return
    if not sys.platform.startswith("linux"):
        return
    before = os.environ.get("LD_PRELOAD")
    if before and not _named():
        return  # the user preloads libraries of their own: their process, their choice
    path = library()
    if path is None or loaded(path):
        return
    env = dict(os.environ)
    env[_RESTORE] = "-" if before is None else "=" + before
    env["LD_PRELOAD"] = f"{path} {before}" if before else str(path)
    command = list(sys.orig_argv if argv is None else argv)
    if not command or not sys.executable:
        return  # an embedded interpreter: nothing to run again
    sys.stdout.flush()
    sys.stderr.flush()
    try:
        os.execve(sys.executable, command, env)
    except OSError:
        return  # could not re-execute: run on under the system's malloc


def _restore() -> None:
    before = os.environ.pop(_RESTORE)
    if before.startswith("="):
        os.environ["LD_PRELOAD"] = before[1:]
    else:
        os.environ.pop("LD_PRELOAD", None)


def describe() -> str:
    """What this process runs under, in one line."""
    choice = setting()
    if choice == SYSTEM:
        return "system malloc (TCAR_ASP_ALLOCATOR=system)"
    path = library()
    if path is None:
        return "system malloc (mimalloc is not installed)"
    state = "loaded" if loaded(path) else "not loaded in this process"
    return f"{choice if choice == DEFAULT else 'custom'}: {path} ({state})"


def register(subparsers) -> None:
    cmd = subparsers.add_parser(
        "allocator", help="which malloc this process runs under (TCAR_ASP_ALLOCATOR)",
        description="Say which C allocator tcar-asp runs under. For a program embedding "
                    "tcar-asp: LD_PRELOAD=\"$(tcar-asp allocator --path)\" python robot.py")
    cmd.add_argument("--path", action="store_true", help="print only the library to preload (nothing for system)")
    cmd.set_defaults(func=_command)


def _command(args) -> int:
    if args.path:
        path = library()
        if path is not None:
            print(path)
        return 0
    print(describe())
    return 0
