"""The engine stays domain-free: no frame, role or world word appears as a string in Python.

Frame names, frame-element names and the bundled world's labels live in
frames/, rules/ and kb/; if one turns up as a string literal in tcar_asp/, a
task type could no longer be changed by editing files alone.
"""

import ast
from pathlib import Path

import rdflib
from rdflib.namespace import RDFS, SKOS

from tcar_asp import catalogue, config
from tcar_asp.corpus import load_corpus

ENGINE = Path(config.PACKAGE_DIR)
#: Words that are also the contract's own keys or the engine's names, not domain knowledge:
#: "robot" (the dialogue's {"robot": ..., "human": ...}), "Entity" (a corpus record class),
#: "paper" (the name of the paper's ranking in the dialogue evaluation).
NOT_DOMAIN = {"robot", "Entity", "paper"}


def _domain_words() -> set[str]:
    words = set(catalogue.frames())
    words |= {e.role for c in load_corpus() for f in c.frames for e in f.elements}
    graph = rdflib.Graph().parse(config.default_world())
    words |= {str(o) for p in (RDFS.label, SKOS.altLabel) for o in graph.objects(None, p)}
    return {w for w in words if len(w) > 2} - NOT_DOMAIN


def _string_literals(path: Path):
    tree = ast.parse(path.read_text(encoding="utf-8"))
    docstrings = {id(n.body[0].value) for n in ast.walk(tree)
                  if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef, ast.AsyncFunctionDef))
                  and n.body and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) and id(node) not in docstrings:
            yield node.lineno, node.value


def test_no_domain_word_is_a_python_string():
    words = _domain_words()
    assert {"Bringing", "Theme", "kitchen"} <= words  # the check would see them
    found = [f"{path.relative_to(ENGINE.parent)}:{line}: {value!r}"
             for path in sorted(ENGINE.rglob("*.py"))
             for line, value in _string_literals(path) if value in words]
    assert not found, "domain words in the engine:\n" + "\n".join(found)
