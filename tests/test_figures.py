"""A figure is named *.png, refused before the work when it could not be written, and written whole or not at all."""

from __future__ import annotations

import pytest

from tcar_asp.errors import InputError
from tcar_asp.figures import png_path, pyplot, save_png

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


def test_a_figure_must_be_named_png(tmp_path):
    with pytest.raises(InputError, match="name it FILE.png"):
        png_path(tmp_path / "figure.svg")
    assert png_path(tmp_path / "Figure.PNG").name == "Figure.PNG"


def test_a_folder_that_cannot_be_made_is_refused_up_front(tmp_path):
    (tmp_path / "a-file").write_text("not a folder")
    with pytest.raises(InputError, match="not a writable folder"):
        png_path(tmp_path / "a-file" / "figure.png")
    assert png_path(tmp_path / "new" / "deeper" / "figure.png")  # folders still to be made are fine
    assert not (tmp_path / "new").exists()  # and the check makes none
    assert [p.name for p in tmp_path.iterdir()] == ["a-file"]  # nor leaves a trial file behind


def test_save_png_writes_a_png_and_makes_its_folder(tmp_path):
    fig, ax = pyplot().subplots()
    ax.bar([0, 1], [0.5, 0.9])
    path = tmp_path / "out" / "figure.png"
    save_png(fig, path)
    assert path.read_bytes()[:8] == PNG_MAGIC


def test_a_failed_write_keeps_the_last_figure(tmp_path, monkeypatch):
    path = tmp_path / "figure.png"
    path.write_bytes(b"the last good figure")
    fig, _ = pyplot().subplots()

    def full_disk(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr("tcar_asp.atomic.os.fsync", full_disk)
    with pytest.raises(InputError, match="No space left on device"):
        save_png(fig, path)
    assert path.read_bytes() == b"the last good figure"
    assert [p.name for p in tmp_path.iterdir()] == ["figure.png"]
