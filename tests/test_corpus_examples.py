"""Hand-written examples (``frames/examples``): the bracket reader, its errors, and a task type taught by files.

The last test is the point of the format: a task type the bundled files do not know ("Cleaning") becomes one the
robot recognises in English and plans, from a catalogue section, a rules file and eight example lines, with no
Python; the parser is trained from them by ``tcar-asp train`` in a fresh process.
"""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tcar_asp import config
from tcar_asp.corpus.examples import parse_example, read_examples
from tcar_asp.errors import ConfigError
from tcar_asp.nlu.gold import gold_frames

CLI = [sys.executable, "-m", "tcar_asp"]
HOUSE = "https://w3id.org/tcar-asp/world/house#"


def _roles(command):
    return [(f.name, command.span_text(f.lexical_unit),
             [(e.role, command.span_text(e.tokens), command.span_text([e.head])) for e in f.elements])
            for f in command.frames]


def test_a_line_becomes_a_command_with_frames_roles_and_heads():
    c = parse_example("could you {Bringing: bring} [Theme: the mug] [Goal: to the kitchen] please", "x:1")
    assert c.id == "x:1" and c.group == "examples"
    assert c.words == ["could", "you", "bring", "the", "mug", "to", "the", "kitchen", "please"]
    assert _roles(c) == [("Bringing", "bring", [("Theme", "the mug", "mug"), ("Goal", "to the kitchen", "kitchen")])]
    assert [t.lemma for t in c.tokens][:3] == ["could", "you", "bring"]
    assert sum(d.head == 0 for d in c.dependencies) == 1  # spaCy's tree, one root
    frame = gold_frames(c)[0]  # the taggers' targets, as for a HuRIC command
    assert (frame.start, frame.end) == (2, 3) and [(e.start, e.end) for e in frame.elements] == [(3, 5), (5, 8)]


def test_an_argument_belongs_to_the_last_task_said_before_it_or_to_the_one_it_names():
    c = parse_example("[Agent: you] {Taking: take} [Theme: the book] and {Placing: put} [Theme: it] "
                      "[Goal: on the shelf] [Source@1: from the table]")
    assert _roles(c) == [
        ("Taking", "take", [("Agent", "you", "you"), ("Theme", "the book", "book"),
                            ("Source", "from the table", "table")]),
        ("Placing", "put", [("Theme", "it", "it"), ("Goal", "on the shelf", "shelf")])]


def test_brackets_nest_as_huric_spans_do():
    c = parse_example("{Taking: take} [Theme: the coke {Being_located: that is} [Location: in the kitchen]]")
    assert _roles(c) == [("Taking", "take", [("Theme", "the coke that is in the kitchen", "coke")]),
                         ("Being_located", "that is", [("Location", "in the kitchen", "kitchen")])]


@pytest.mark.parametrize("line, says", [
    ("{Taking: take} [Theme: the mug", "[Theme: ... is not closed"),
    ("take ] the mug", "']' at column 6 closes no bracket"),
    ("{Taking: take] the mug", "']' at column 14 closes no bracket"),
    ("{Taking take} the mug", "'{' at column 1 is not followed by a name and a colon"),
    ("{Taknig: take} the mug", "Taknig is not a frame of frames/catalogue.toml"),
    ("{Taking: take} [Theme@2: it]", "the line has 1 task(s)"),
    ("{Taking@1: take} it", "only an argument names its task"),
    ("{Taking: ta}ke it", "cuts the word 'take'"),
    ("take [Theme: the mug]", "no {Frame: words} on the line"),
    ("{Taking: take} [Theme:   ]", "[Theme: ...] holds no words"),
])
def test_a_malformed_line_says_what_is_wrong(line, says):
    with pytest.raises(ValueError) as err:
        parse_example(line)
    assert says in str(err.value)


def test_files_are_read_in_order_without_comments_or_a_bom_and_an_error_names_file_and_line(tmp_path: Path):
    (tmp_path / "b.txt").write_text("\ufeff{Closure: open} [Containing_object: the fridge]\n", encoding="utf-8")
    (tmp_path / "a.txt").write_text("# comment\n\n{Motion: go} [Goal: to the kitchen]\n")
    (tmp_path / "notes.md").write_text("{Closure: open} [Containing_object: the door]\n")  # not an example file
    assert [(c.id, c.sentence) for c in read_examples(tmp_path)] == [
        ("a:3", "go to the kitchen"), ("b:1", "open the fridge")]
    (tmp_path / "b.txt").write_text("{Closure: open} [Containing_object: the fridge]\n{Closure: open the door\n")
    with pytest.raises(ConfigError, match=r"b\.txt:2: \{Closure: \.\.\. is not closed"):
        read_examples(tmp_path)


def test_the_suggestions_count_the_examples_frames(tmp_path: Path, monkeypatch):
    from tcar_asp.corpus import examples
    from tcar_asp.dialogue import strategy

    before = strategy.TaskRanker.from_commands(examples.training_corpus())
    (tmp_path / "doors.txt").write_text("{Closure: seal} [Containing_object: the door] [Time: now]\n")
    monkeypatch.setattr(examples, "examples_dir", lambda: tmp_path)
    strategy._default_ranker.cache_clear()
    try:
        ranker = strategy.default_ranker()
        assert ranker.frequency["Closure"] == before.frequency["Closure"] + 1
        assert "Time" in ranker.roles_of("Closure") and "Time" not in before.roles_of("Closure")
        assert before.is_new_verb(["seal"]) and not ranker.is_new_verb(["seal"])
    finally:
        strategy._default_ranker.cache_clear()


def _home(tmp_path: Path) -> Path:
    """A copy of the knowledge folders to edit, as a user's ``TCAR_ASP_HOME``."""
    home = tmp_path / "home"
    for d in config.RESOURCE_DIRS:
        shutil.copytree(config.resource_root() / d, home / d)
    return home


def _env(home: Path, cache: Path) -> dict[str, str]:
    return {**os.environ, "TCAR_ASP_HOME": str(home), "TCAR_ASP_CACHE": str(cache),
            "TCAR_ASP_USER_RULES": str(home / "no-user-rules")}


def _run(home: Path, cache: Path, *args: str, stdin: str = ""):
    return subprocess.run([*CLI, *args], input=stdin, capture_output=True, text=True, env=_env(home, cache),
                          timeout=600)


def _model_key(home: Path, cache: Path) -> str:
    code = "from tcar_asp.nlu.cache import model_key; print(model_key())"
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          env=_env(home, cache)).stdout.strip()


def test_an_example_file_retrains_the_parser_and_a_bad_one_is_one_line(tmp_path: Path):
    home = _home(tmp_path)
    keys = [_model_key(home, tmp_path / "cache")]
    (home / "frames" / "examples").mkdir(exist_ok=True)
    (home / "frames" / "examples" / "doors.txt").write_text("{Closure: shut} [Containing_object: the door]\n")
    keys.append(_model_key(home, tmp_path / "cache"))
    assert keys[0] and keys[0] != keys[1]
    shown = _run(home, tmp_path / "cache", "corpus", "examples")
    assert shown.returncode == 0 and "doors:1  shut the door" in shown.stdout
    assert "Closure [shut]; Containing_object=the door" in shown.stdout
    stats = json.loads(_run(home, tmp_path / "cache", "corpus", "stats", "--json").stdout)
    assert stats["groups"]["examples"] == {"commands": 1, "frames": 1} and stats["commands"] == 657
    (home / "frames" / "examples" / "doors.txt").write_text("{Closure: shut} [Containing_object the door]\n")
    bad = _run(home, tmp_path / "cache", "solve", "-", stdin="shut the door")
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
    assert bad.stderr.strip().splitlines() == [
        f"tcar-asp: {home / 'frames' / 'examples' / 'doors.txt'}:1: '[' at column 17 is not followed by a name "
        "and a colon"]


CLEANING_FRAME = """
[frames.Cleaning]
kind = "action"
name = "cleaning"
gloss = "wipe a piece of furniture clean"
lexical_units = ["wipe", "clean"]
"""

CLEANING_QUESTIONS = """
[missing.Cleaning]
Location = ["What should I {lexical_unit}?"]
"""

CLEANING_RULES = (Path(__file__).parent / "data" / "cleaning.lp").read_text()

CLEANING_EXAMPLES = """# Cleaning: wiping a piece of furniture
{Cleaning: wipe} [Location: the kitchen table]
{Cleaning: clean} [Location: the shelf]
please {Cleaning: wipe} [Location: the table in the living room]
could you {Cleaning: clean} [Location: the counter]
{Cleaning: wipe} [Location: the desk] please
robot {Cleaning: clean} [Location: the dining table]
{Motion: go} [Goal: to the kitchen] and {Cleaning: wipe} [Location: the table]
{Cleaning: clean} [Location: the nightstand in the bedroom]
"""


def _solve(home: Path, cache: Path, text: str) -> dict:
    out = _run(home, cache, "solve", "-", "--json", stdin=text)
    assert out.returncode in (0, 3, 4, 5), out.stderr
    return json.loads(out.stdout)


def test_a_new_task_type_is_recognised_in_english_from_files_alone(tmp_path: Path):
    home, cache = _home(tmp_path), tmp_path / "cache"
    with open(home / "frames" / "catalogue.toml", "a") as fh:
        fh.write(CLEANING_FRAME)
    with open(home / "frames" / "questions.toml", "a") as fh:
        fh.write(CLEANING_QUESTIONS)
    (home / "rules" / "cleaning.lp").write_text(CLEANING_RULES)
    (home / "frames" / "examples").mkdir(exist_ok=True)
    (home / "frames" / "examples" / "cleaning.txt").write_text(CLEANING_EXAMPLES)
    trained = _run(home, cache, "train", "--quiet")
    assert trained.returncode == 0, trained.stderr
    assert "trained on 664 commands (8 of them examples of frames/examples)" in trained.stdout

    out = _solve(home, cache, "please wipe the coffee table")  # neither the words nor the table of any example
    assert out["status"] == "planned" and [t["frame"] for t in out["tasks"]] == ["Cleaning"]
    assert out["tasks"][0]["entities"] == {"Location": HOUSE + "coffee_table"}
    assert [(s["action"], s["args"]) for s in out["plan"][-2:]] == [
        ("move", [HOUSE + "coffee_table"]), ("wipe", [HOUSE + "coffee_table"])]

    out = _solve(home, cache, "go to the bedroom and clean the nightstand")
    assert [t["frame"] for t in out["tasks"]] == ["Motion", "Cleaning"]
    assert out["plan"][-1] == {"action": "wipe", "args": [HOUSE + "nightstand"]}

    out = _solve(home, cache, "wipe it")  # nothing to refer to: the domain's own question
    assert out["status"] == "needs_input" and out["question"] == "What should I wipe?"

    out = _solve(home, cache, "bring me the mug")  # HuRIC's tasks as before
    assert out["status"] == "planned" and [t["frame"] for t in out["tasks"]] == ["Bringing"]
