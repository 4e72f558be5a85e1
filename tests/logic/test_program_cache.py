"""The remembered static/dynamic split of the rules is the analysis's own answer, and survives damage."""

from tcar_asp.logic import program as P


def _fresh(files):
    statements = P._parse(files)
    blocks = P._Blocks()
    return [out for s in statements for out in blocks.program(s)]


def test_remembered_split_equals_the_analysis(tmp_path, monkeypatch):
    monkeypatch.setenv("TCAR_ASP_CACHE", str(tmp_path))
    files = P.rule_files([])
    statements = _fresh(files)
    expected = P._split(statements)
    assert expected[0] and expected[1]  # the bundled rules do have world-only parts
    first = P._remembered_split(files, statements)  # computed and written
    (cached,) = (tmp_path / "rules").glob("split-*.json")
    second = P._remembered_split(files, statements)  # read back
    assert first == second == expected
    cached.write_text("{not json")
    assert P._remembered_split(files, statements) == expected  # damaged: analysed again
