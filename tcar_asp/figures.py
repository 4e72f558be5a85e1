"""PNG figures of the evaluations, named, rendered and written in one way.

An evaluation runs for minutes before it draws, so the figure's name is checked
before it starts (``png_path``), and the figure is rendered in memory and
written with :func:`~tcar_asp.atomic.write_atomic`: a full disk or a folder
that cannot be written is one line (exit 2), never a traceback or a
half-written PNG over the last good one.  matplotlib's Agg backend draws
without a display, as on a robot or in CI.
"""

from __future__ import annotations

import io
import tempfile
from pathlib import Path

from .atomic import write_atomic
from .errors import InputError


def png_path(name: str | Path) -> Path:
    """The path of a figure to write, refused unless it is named ``*.png`` in a folder that can be made and written."""
    path = Path(name)
    if path.suffix.lower() != ".png":
        raise InputError(f"{path}: the plot is written as PNG; name it FILE.png")
    folder = path.absolute().parent
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    try:
        with tempfile.TemporaryFile(dir=folder):  # a trial write: permission bits do not bind root, /proc does
            pass
    except OSError:
        raise InputError(f"{path}: cannot write the plot: {folder} is not a writable folder") from None
    return path


def pyplot():
    """matplotlib's pyplot on the Agg backend (imported only by the commands that draw)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_png(fig, path: Path, dpi: int = 120) -> None:
    """Write ``fig`` to ``path`` as PNG, atomically, creating its folder; the figure is closed."""
    buffer = io.BytesIO()
    try:
        fig.savefig(buffer, format="png", dpi=dpi)
    finally:
        pyplot().close(fig)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise InputError(f"{path}: cannot write the plot: {err.strerror or err}") from None
    write_atomic(path, buffer.getvalue())
