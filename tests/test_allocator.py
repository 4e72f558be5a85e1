"""The command line re-executes itself under mimalloc, and leaves its children the user's environment."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tcar_asp import allocator

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="LD_PRELOAD is Linux's")

#: a library any Linux process may preload without effect (the C math library)
HARMLESS = "libm.so.6"

PROBE = ("import os; from tcar_asp import allocator; allocator.start(); "
         "print(repr(os.environ.get('LD_PRELOAD')), allocator.loaded(allocator.library('mimalloc')))")


def _env(**settings: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("LD_PRELOAD", allocator.SETTING)}
    env.update(settings)
    return env


def _run(args: list[str], **settings: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *args], env=_env(**settings), capture_output=True, text=True,
                          timeout=60)


def test_the_mimalloc_wheel_is_found():
    path = allocator.library("mimalloc")
    assert path is not None and path.is_file() and path.name.startswith("libmimalloc.so")


def test_the_command_runs_under_mimalloc_by_default():
    done = _run(["-m", "tcar_asp", "allocator"])
    assert done.returncode == 0, done.stderr
    assert "libmimalloc.so" in done.stdout and "(loaded)" in done.stdout


def test_system_means_no_reexecution():
    done = _run(["-m", "tcar_asp", "allocator"], TCAR_ASP_ALLOCATOR="system")
    assert done.returncode == 0 and done.stdout.startswith("system malloc")
    assert _run(["-c", PROBE], TCAR_ASP_ALLOCATOR="system").stdout.split() == ["None", "False"]


def test_the_reexecuted_process_gives_children_the_users_environment():
    # no LD_PRELOAD before: none after, and mimalloc mapped all the same
    assert _run(["-c", PROBE]).stdout.split() == ["None", "True"]
    # the user's own preload comes back as it was, once an allocator is named
    out = _run(["-c", PROBE], LD_PRELOAD=HARMLESS, TCAR_ASP_ALLOCATOR="mimalloc").stdout.split()
    assert out == [repr(HARMLESS), "True"]


def test_a_users_own_preload_is_left_alone():
    assert _run(["-c", PROBE], LD_PRELOAD=HARMLESS).stdout.split() == [repr(HARMLESS), "False"]


def test_a_setting_naming_no_library_is_one_line_and_exit_2():
    done = _run(["-m", "tcar_asp", "allocator"], TCAR_ASP_ALLOCATOR="/no/such/libmalloc.so")
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "TCAR_ASP_ALLOCATOR" in done.stderr and "Traceback" not in done.stderr


def test_path_prints_what_to_preload():
    done = _run(["-m", "tcar_asp", "allocator", "--path"])
    assert done.returncode == 0 and done.stdout.strip() == str(allocator.library("mimalloc"))
    assert _run(["-m", "tcar_asp", "allocator", "--path"], TCAR_ASP_ALLOCATOR="system").stdout == ""


def test_mimalloc_missing_is_an_error_only_when_named(monkeypatch):
    monkeypatch.setattr(allocator, "_mimalloc", lambda: None)
    monkeypatch.delenv(allocator.SETTING, raising=False)
    assert allocator.library() is None and allocator.describe().startswith("system malloc")
    monkeypatch.setenv(allocator.SETTING, "mimalloc")
    with pytest.raises(allocator.ConfigError, match="not installed"):
        allocator.library()
