"""The remembered analyses of the rules (step blocks, static/dynamic split, pruning) are their own answers, and survive damage."""

from tcar_asp.logic import program as P
from tcar_asp.logic import prune


def _fresh(files):
    statements = P._parse(files)
    blocks = P._Blocks()
    return [out for s in statements for out in blocks.program(s)]


def _answers(prog: P.Program) -> tuple:
    return ([str(s) for s in prog.static], [str(s) for s in prog.dynamic], prog.static_predicates,
            prune.encode(prog.analysis), prog.mentions)


def test_remembered_analyses_equal_the_analyses(tmp_path, monkeypatch):
    monkeypatch.setenv("TCAR_ASP_CACHE", str(tmp_path))
    files = P.rule_files([])
    statements = _fresh(files)
    moved, preds = P._split(statements)
    assert moved and preds  # the bundled rules do have world-only parts
    expected = P._program(statements, (), moved, preds, None)
    expected.analysis = prune.analyse(expected.dynamic, P._PRUNED_PARTS)
    expected.mentions = [P._mentioned(st) for st in expected.dynamic]
    assert expected.analysis is not None and expected.analysis.rules
    first = P._remembered(files, P._parse(files), ())  # computed and written
    (cached,) = (tmp_path / "rules").glob("split-*.json")
    second = P._remembered(files, P._parse(files), ())  # read back
    assert _answers(first) == _answers(second) == _answers(expected)
    cached.write_text("{not json")
    assert _answers(P._remembered(files, P._parse(files), ())) == _answers(expected)  # damaged: analysed again
