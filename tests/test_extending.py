"""A new task type is added by editing files only: a rules folder, no Python.

The test teaches the robot a frame the bundled files do not know ("Cleaning":
wipe a piece of furniture) with one .lp file holding its template and its
primitive action, then plans for it through the public solve API.
"""

from pathlib import Path

from tcar_asp.kb import load_world
from tcar_asp.logic.solver import SolveOptions, solve
from tcar_asp.tasks import Argument, ParsedInstruction, Task

CLEANING = (Path(__file__).parent / "data" / "cleaning.lp").read_text()

HOUSE = "https://w3id.org/tcar-asp/world/house#"


def _wipe(phrase: str, head: str) -> ParsedInstruction:
    words = ["wipe", *phrase.split()]
    arg = Argument("Location", phrase, 1, len(words), head)
    return ParsedInstruction(" ".join(words), words, [Task("Cleaning", "wipe", 0.9, [arg], 0, 1)])


def test_a_new_task_type_from_a_rules_file(tmp_path: Path):
    (tmp_path / "cleaning.lp").write_text(CLEANING)
    world = load_world()
    out = solve(_wipe("the kitchen table", "table"), world, options=SolveOptions(rules_dirs=[tmp_path]))
    assert out.status == "planned", (out.status, out.explanation, out.question)
    assert out.plan[-1].action == "wipe" and out.plan[-1].args == [HOUSE + "kitchen_table"]
    assert out.plan[-2].action == "move" and out.plan[-2].args == [HOUSE + "kitchen_table"]
    assert out.tasks[0].entities == {"Location": HOUSE + "kitchen_table"}


def test_without_the_file_the_task_type_is_unknown(tmp_path: Path):
    out = solve(_wipe("the kitchen table", "table"), load_world())
    assert out.status != "planned"
