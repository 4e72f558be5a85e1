"""Only the facts of the individuals an instruction can concern enter its Control: every outcome stays the same."""

from __future__ import annotations

import pytest
from rdflib import RDF, RDFS, Literal, Namespace

from build import W, instruction as I
from tcar_asp.logic import program as P
from tcar_asp.logic.facts import instruction_facts
from tcar_asp.logic.solver import SolveOptions, solve
from tcar_asp.outcome import Hints

TCAR = Namespace("https://w3id.org/tcar-asp/vocab#")
H = Namespace(W)


def _whole_world(self, instruction):
    """What relevant_rows gives when nothing is left out."""
    return {sig: list(range(len(rows))) for sig, rows in self.facts.by_signature.items()}


def crowded(world, n: int = 30, held: bool = False):
    """The example world with ``n`` unmentioned objects on its furniture (the robot holding the first)."""
    furniture = sorted(world.graph.subjects(RDF.type, TCAR.Furniture))
    for i in range(n):
        thing = H[f"extra{i}"]
        world.graph.add((thing, RDF.type, TCAR.Object))
        world.graph.add((thing, RDFS.label, Literal(f"extra {i}")))
        if held and i == 0:
            world.graph.add((H.robot, TCAR.holds, thing))
        else:
            world.graph.add((thing, TCAR.at, furniture[i % len(furniture)]))
    return world


def _bring(theme, to=("me", "me")):
    return ("Bringing", "bring", {"Theme": (f"the {theme}", theme), "Beneficiary" if to[0] == "me" else "Goal": to})


CASES = {
    "the coke is in the closed fridge": (I("Bring me the coke.", _bring("coke")), None),
    "two tables: which one?": (I("Put the mug on the table.", ("Placing", "Put", {
        "Theme": ("the mug", "mug"), "Goal": ("on the table", "table")})), None),
    "the answer to a which question": (I("Put the mug on the table.", ("Placing", "Put", {
        "Theme": ("the mug", "mug"), "Goal": ("on the table", "table")})),
        Hints(referents={(0, "Goal"): W + "coffee_table"})),
    "where is the remote": (I("Where is the remote?", ("Being_located", "is", {"Theme": ("the remote", "remote")})), None),
    "where is alice": (I("Where is Alice?", ("Being_located", "is", {"Theme": ("alice", "alice")})), None),
    "what is on a table (its contents are asked for)": (I("What is on the kitchen table?", ("Being_located", "is", {
        "Theme": ("what", "what"), "Location": ("on the kitchen table", "table")})), None),
    "a pronoun takes the earlier task's theme": (I("Take the mug and bring it to me.",
        ("Taking", "Take", {"Theme": ("the mug", "mug")}),
        ("Bringing", "bring", {"Theme": ("it", "it"), "Beneficiary": ("to me", "me")})), None),
    "a pronoun answered in the dialogue": (I("Put it on the bookshelf.", ("Placing", "Put", {
        "Theme": ("it", "it"), "Goal": ("on the bookshelf", "bookshelf")})), Hints(arguments={(0, "Theme"): "the keys"})),
    "here is where the speaker is": (I("Bring the book here.", ("Bringing", "Bring", {
        "Theme": ("the book", "book"), "Goal": ("here", "here")})), None),
    "a room through the hallway": (I("Go to the bedroom.", ("Motion", "Go", {"Goal": ("to the bedroom", "bedroom")})), None),
    "put down what the robot holds": (I("Put it down.", ("Placing", "Put", {"Theme": ("it", "it"),
                                                                            "Area": ("down", "down")})), None),
    "a device": (I("Turn on the tv.", ("Change_operational_state", "Turn", {
        "Operational_state": ("on", "on"), "Device": ("the tv", "tv")})), None),
    "no such thing": (I("Bring me the umbrella.", _bring("umbrella")), None),
    "the wrong source": (I("Bring me the book from the kitchen table.", ("Bringing", "Bring", {
        "Beneficiary": ("me", "me"), "Theme": ("the book", "book"), "Source": ("from the kitchen table", "table")})),
        None),
}
OPTIONS = {"world": SolveOptions(), "static templates": SolveOptions(use_world_context=False),
           "no coreference": SolveOptions(resolve_pronouns=False)}


@pytest.mark.parametrize("held", [False, True], ids=["hand empty", "robot holds an unmentioned object"])
@pytest.mark.parametrize("case", sorted(CASES))
def test_the_relevant_facts_give_the_whole_worlds_outcome(case, held, world, monkeypatch):
    parsed, hints = CASES[case]
    world = crowded(world, held=held)
    got = {name: solve(parsed, world, hints, opts) for name, opts in OPTIONS.items()}
    knowledge = P.knowledge(world, P.program(P.rule_files([])))
    rows = knowledge.relevant_rows(P.prune.Known.of(instruction_facts(parsed, hints)))
    kept, total = sum(map(len, rows.values())), sum(map(len, knowledge.facts.by_signature.values()))
    assert kept < total - 30  # the unmentioned objects' facts are left out ...
    monkeypatch.setattr(P.Knowledge, "relevant_rows", _whole_world)
    for name, opts in OPTIONS.items():  # ... and nothing changes
        assert solve(parsed, world, hints, opts) == got[name], name


def test_what_the_robot_holds_is_relevant_and_matters():
    """The robot holds an object no one mentions: it must put it down before taking the mug."""
    take = I("Take the mug.", ("Taking", "Take", {"Theme": ("the mug", "mug")}))
    empty = solve(take, crowded(_fresh()))
    full = solve(take, crowded(_fresh(), held=True))
    assert full.status == empty.status == "planned"
    assert len(full.plan) > len(empty.plan)
    assert any(W + "extra0" in step.args for step in full.plan)


def _fresh():
    from build import EXAMPLE_WORLD
    from tcar_asp.kb.world import load_world
    return load_world(EXAMPLE_WORLD)


def test_the_ground_program_does_not_grow_with_unmentioned_objects():
    """Load-independent evidence: the Control's ground atoms for 10 and 300 unmentioned objects."""
    from tcar_asp.logic.solver import solve_run

    parsed = CASES["the coke is in the closed fridge"][0]
    sizes = []
    for n in (10, 300):
        _out, run = solve_run(parsed, crowded(_fresh(), n))
        sizes.append(run.ctl.statistics["problem"]["lp"]["atoms"])
    assert sizes[1] <= sizes[0] * 1.02


def test_corpus_commands_give_the_whole_worlds_outcome(monkeypatch):
    """Every 12th HuRIC command (the real parser), on its own map, in the three configurations."""
    from tcar_asp.corpus import load_corpus
    from tcar_asp.kb.semantic_map import world_from_command
    from tcar_asp.nlu.parser import Parser

    parser = Parser.load(progress=False)
    runs = [(parser.parse_tokens(c.words), world_from_command(c)) for c in load_corpus()[::12]]
    got = [solve(parsed, world, None, opts) for parsed, world in runs for opts in OPTIONS.values()]
    left_out = 0
    for parsed, world in runs:
        knowledge = P.knowledge(world, P.program(P.rule_files([])))
        rows = knowledge.relevant_rows(P.prune.Known.of(instruction_facts(parsed, None)))
        left_out += sum(map(len, knowledge.facts.by_signature.values())) - sum(map(len, rows.values()))
    assert left_out > 0
    monkeypatch.setattr(P.Knowledge, "relevant_rows", _whole_world)
    assert [solve(parsed, world, None, opts) for parsed, world in runs for opts in OPTIONS.values()] == got
