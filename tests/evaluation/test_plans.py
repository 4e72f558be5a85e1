"""The plan evaluation: gold construction, folds, scoring and the command's JSON on a few real commands."""

from __future__ import annotations

import copy
import json
from collections import Counter

import pytest

from tcar_asp.cli import main
from tcar_asp.corpus import load_corpus
from tcar_asp.evaluation.gold import gold_instruction, gold_referents, gold_run, world_iris
from tcar_asp.evaluation.protocol import assign_folds
from tcar_asp.evaluation.report import ALL, COUNTS
from tcar_asp.evaluation.runner import run_system
from tcar_asp.evaluation.scoring import MISPARSE, UNANSWERED, score_command
from tcar_asp.evaluation.systems import COMPLETE, SYSTEMS
from tcar_asp.kb.semantic_map import world_from_command
from tcar_asp.nlu.gold import gold_frames
from tcar_asp.tasks import ParsedInstruction


@pytest.fixture(scope="module")
def corpus():
    return load_corpus()


@pytest.fixture(scope="module")
def by_id(corpus):
    return {c.id: c for c in corpus}


def test_systems_add_one_switch_each():
    switches = [(s.dialogue, s.world_context, s.pronouns) for s in SYSTEMS]
    assert switches == [(False, False, False), (True, False, False), (True, True, False), (True, True, True)]
    assert COMPLETE is SYSTEMS[-1]


def test_gold_instruction_follows_the_annotation(corpus):
    for command in corpus[:50]:
        gold = gold_instruction(command)
        frames = gold_frames(command)
        assert [t.frame for t in gold.tasks] == [f.name for f in frames]
        for task, frame in zip(gold.tasks, frames):
            assert (task.lu_start, task.lu_end) == frame.lu
            assert [(a.role, a.start, a.end) for a in task.arguments] == [(e.role, e.start, e.end)
                                                                         for e in frame.elements]
            assert all(a.text == " ".join(command.words[a.start:a.end]) for a in task.arguments)


def test_gold_referents_are_the_groundings_of_the_heads(by_id):
    command = by_id["3483"]  # bring the book on the table in the kitchen
    world = world_from_command(command)
    gold = gold_instruction(command)
    referents, unmapped = gold_referents(command, gold, world)
    iris = set(world_iris(world).values())
    assert set(referents.values()) <= iris
    assert referents[(0, "Theme")].endswith("#book_1484050845354")
    assert referents[(0, "Goal")].endswith("#table_1484050846038")  # the head, not the kitchen
    assert not unmapped


def test_two_frames_of_one_lexical_unit_keep_their_own_referents(by_id):
    command = by_id["3516"]  # please go to the kitchen and then in the bathroom: two Motions of one "go"
    gold = gold_instruction(command)
    assert (gold.tasks[0].lu_start, gold.tasks[0].lu_end) == (gold.tasks[1].lu_start, gold.tasks[1].lu_end)
    referents, _ = gold_referents(command, gold, world_from_command(command))
    assert "#kitchen_" in referents[(0, "Goal")] and "#bathroom_" in referents[(1, "Goal")]


def test_a_pronoun_grounded_outside_the_map_gives_no_referent(by_id):
    command = by_id["3381"]  # take the newspaper from the stand and put it on the coffee table
    world = world_from_command(command)
    referents, unmapped = gold_referents(command, gold_instruction(command), world)
    assert (1, "Theme") not in referents and (1, "Theme") in unmapped
    assert referents[(1, "Goal")].endswith("#table_1484052274513")  # no head annotated: the core's last noun


def test_folds_are_seeded_stratified_and_cover_every_command(corpus):
    folds = assign_folds(corpus, 10, seed=0)
    assert folds == assign_folds(corpus, 10, seed=0)
    assert set(folds) == {c.id for c in corpus} and set(folds.values()) == set(range(10))
    sizes = Counter(folds.values())
    assert max(sizes.values()) - min(sizes.values()) <= 1
    for group in {c.group for c in corpus}:
        per = Counter(folds[c.id] for c in corpus if c.group == group)
        assert max(per.values()) - min(per.get(k, 0) for k in range(10)) <= 1
    assert folds != assign_folds(corpus, 10, seed=1)


def test_the_gold_parse_planned_by_the_complete_system_is_correct(by_id):
    command = by_id["3381"]
    world = world_from_command(command)
    gold = gold_run(command, world, COMPLETE.solve_options())
    assert gold.solved and gold.goal(0) and gold.goal(1)
    done = run_system(COMPLETE, gold.instruction, world, participant=lambda q, o: None)
    results = score_command(command, gold, gold.instruction, done.run)
    assert [(r.identified, r.planned, r.correct) for r in results] == [(True, True, True)] * 2


def test_a_wrong_parse_is_not_correct(by_id):
    command = by_id["3381"]
    world = world_from_command(command)
    gold = gold_run(command, world, COMPLETE.solve_options())
    no_tasks = ParsedInstruction(gold.instruction.text, gold.instruction.tokens, [])
    done = run_system(COMPLETE, no_tasks, world, participant=lambda q, o: None)
    results = score_command(command, gold, no_tasks, done.run)
    assert all(not r.identified and not r.correct and r.failure == MISPARSE for r in results)


def test_a_frame_the_world_rereads_counts_as_identified_but_not_by_the_parser(by_id):
    command = by_id["3381"]  # take the newspaper from the stand and put it on the coffee table
    world = world_from_command(command)
    gold = gold_run(command, world, COMPLETE.solve_options())
    parsed = copy.deepcopy(gold.instruction)
    # the parser hesitates: Bringing (no recipient said, so only by default the speaker) or Taking
    parsed.tasks[0].frame, parsed.tasks[0].confidence = "Bringing", 0.53
    parsed.tasks[0].alternatives = [("Taking", 0.46)]
    done = run_system(COMPLETE, parsed, world, participant=lambda q, o: None)
    assert done.run.outcome.tasks[0].frame == "Taking"
    first = score_command(command, gold, parsed, done.run)[0]
    assert first.identified and not first.parser_identified and first.correct
    # without world context the parser's reading is what is acted on: not identified, not correct
    baseline = run_system(SYSTEMS[0], parsed, world, participant=lambda q, o: None)
    first = score_command(command, gold, parsed, baseline.run)[0]
    assert not first.identified and not first.parser_identified and not first.correct


def test_without_dialogue_a_missing_argument_stays_a_question(by_id):
    command = by_id["3381"]
    world = world_from_command(command)
    gold = gold_run(command, world, COMPLETE.solve_options())
    parsed = gold_instruction(command)
    parsed.tasks[0].arguments = [a for a in parsed.tasks[0].arguments if a.role != "Theme"]
    asked = []
    done = run_system(SYSTEMS[0], parsed, world, participant=lambda q, o: asked.append(q) or "the newspaper")
    assert done.run.outcome.status == "needs_input" and not asked
    results = score_command(command, gold, parsed, done.run, done.unanswered)
    assert results[0].failure == UNANSWERED and not results[0].planned
    with_dialogue = run_system(SYSTEMS[1], parsed, world, participant=lambda q, o: asked.append(q) or "the newspaper")
    assert asked and asked[0].role == "Theme" and with_dialogue.turns >= 1


def test_eval_plans_json_on_a_few_commands(tmp_path, capsys):
    plot, failures = tmp_path / "plans.png", tmp_path / "failures.md"
    code = main(["eval", "plans", "--protocol", "in-sample", "--limit", "8", "--systems", "baseline", "complete",
                 "--json", "--no-progress", "--plot", str(plot), "--failures", str(failures)])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert "in_sample" in data and "cv" not in data
    per_system = data["in_sample"]
    assert set(per_system) == {"baseline", "complete"}
    for counts in per_system.values():
        assert ALL in counts
        for group, c in counts.items():
            assert set(c) == set(COUNTS)
            assert c["correct"] <= c["planned"] <= c["tasks"] and c["identified"] <= c["tasks"]
            assert c["unsupported_handled"] <= c["unsupported"] <= c["tasks"]
        groups = [g for g in counts if g != ALL]
        assert counts[ALL]["tasks"] == sum(counts[g]["tasks"] for g in groups)
        assert counts[ALL]["commands"] == 8
    assert per_system["complete"][ALL]["planned"] >= per_system["baseline"][ALL]["planned"]
    assert data["gains"]["in_sample"][0]["from"] == "baseline"
    assert plot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert failures.read_text().startswith("## Complete, in-sample")


def test_bad_options_are_one_line_errors(capsys):
    assert main(["eval", "plans", "--groups", "Nowhere", "--no-progress"]) == 2
    assert "unknown group Nowhere" in capsys.readouterr().err
    assert main(["eval", "plans", "--systems", "oracle", "--no-progress"]) == 2
    assert main(["eval", "plans", "--plot", "out.svg", "--no-progress"]) == 2
