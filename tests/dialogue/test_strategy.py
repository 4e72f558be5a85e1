"""The T' ranking counted from the bundled corpus (the parser's training data)."""

from collections import Counter

from tcar_asp.corpus import load_corpus
from tcar_asp.dialogue.strategy import TaskRanker, default_ranker


def _order(ranked):
    return [r.frame for r in ranked]


def test_counts_follow_the_corpus():
    ranker = default_ranker()
    commands = load_corpus()
    expected = Counter(f.name for c in commands for f in c.frames
                       if {"Theme", "Source"} <= {e.role for e in f.elements})
    assert ranker.counts({"Theme", "Source"}) == +Counter({k: v for k, v in expected.items()
                                                           if k in {f for f, _ in ranker.instances}})


def test_ranking_is_a_distribution_sorted_best_first():
    for combine in ("mix", "product"):
        ranked = default_ranker(combine=combine, relax=False).rank({"Theme", "Goal"}, parser={"Motion": 0.7})
        probs = [r.probability for r in ranked]
        assert abs(sum(probs) - 1) < 1e-9 and probs == sorted(probs, reverse=True)


def test_product_weighs_the_parser_by_how_well_the_roles_fit():
    instances = (("Placing", frozenset({"Theme", "Goal"})),) * 5 + (("Motion", frozenset({"Goal"})),) * 5
    ranker = TaskRanker(instances, combine="product")
    # the parser prefers Motion, but no Motion instance has a Theme
    assert _order(ranker.rank({"Theme", "Goal"}, parser={"Motion": 0.6, "Placing": 0.4}))[0] == "Placing"
    assert _order(ranker.rank({"Goal"}, parser={"Motion": 0.6, "Placing": 0.4}))[0] == "Motion"
    # every known type is ranked, the refused ones excepted
    assert _order(ranker.rank({"Goal"}, exclude=["Motion"])) == ["Placing"]


def test_a_role_only_one_task_has_points_at_it():
    assert _order(default_ranker().rank({"Cotheme"}))[0] == "Cotheme"


def test_excluded_tasks_are_not_suggested():
    ranked = _order(default_ranker().rank({"Theme", "Goal"}, exclude=["Bringing"]))
    assert ranked and "Bringing" not in ranked


def test_empty_argument_types_fall_back_to_frequency():
    ranker = default_ranker(parser_weight=0.0)
    assert _order(ranker.rank(set())) == [f for f, _ in sorted(ranker.frequency.items(), key=lambda kv: (-kv[1], kv[0]))]


def test_subset_or_equal_counts_exact_role_sets_and_proper_subset_does_not():
    instances = (("Placing", frozenset({"Theme", "Goal"})), ("Bringing", frozenset({"Theme", "Goal", "Beneficiary"})))
    assert _order(TaskRanker(instances, combine="mix", parser_weight=0.0, generalise=False, relax=False).rank({"Theme", "Goal"})) == ["Bringing", "Placing"]
    assert _order(TaskRanker(instances, combine="mix", parser_weight=0.0, generalise=False, relation="proper", relax=False).rank({"Theme", "Goal"})) == ["Bringing"]


def test_backoff_drops_the_rarest_role():
    instances = (("Placing", frozenset({"Theme", "Goal"})),) * 3 + (("Motion", frozenset({"Goal"})),)
    ranker = TaskRanker(instances, combine="mix", parser_weight=0.0, generalise=False, relax=False)
    assert _order(ranker.rank({"Theme", "Goal", "Manner"})) == ["Placing"]
    assert TaskRanker(instances, combine="mix", parser_weight=0.0, generalise=False, backoff=False, relax=False).rank({"Theme", "Goal", "Manner"}) == []


def test_relaxing_the_evidence_reaches_every_known_task_least_likely_last():
    instances = ((("Placing", frozenset({"Theme", "Goal"})),) * 3 + (("Motion", frozenset({"Goal"})),) * 2
                 + (("Cotheme", frozenset({"Cotheme"})),))
    ranked = TaskRanker(instances, combine="mix", parser_weight=0.0, generalise=False).rank({"Theme", "Goal"})
    assert _order(ranked) == ["Placing", "Motion", "Cotheme"]
    assert ranked[0].probability == 1.0 and ranked[1].probability == 0.0


def test_ties_are_broken_by_the_parser():
    instances = (("Placing", frozenset({"Theme"})), ("Taking", frozenset({"Theme"})))
    ranker = TaskRanker(instances, combine="mix", parser_weight=0.0, generalise=False)
    assert _order(ranker.rank({"Theme"}, parser={"Taking": 0.2, "Placing": 0.1})) == ["Taking", "Placing"]
    assert _order(ranker.rank({"Theme"}, parser={"Placing": 0.2, "Taking": 0.1})) == ["Placing", "Taking"]


def test_parser_weight_brings_in_the_parsers_alternatives():
    instances = (("Placing", frozenset({"Goal"})),) * 9 + (("Motion", frozenset({"Goal"})),)
    parser = {"Change_operational_state": 0.9, "Motion": 0.1}
    assert "Change_operational_state" not in _order(TaskRanker(instances, combine="mix", parser_weight=0.0, generalise=False, relax=False).rank({"Goal"}, parser=parser))
    mixed = TaskRanker(instances + (("Change_operational_state", frozenset({"Device"})),), combine="mix", generalise=False,
                       parser_weight=0.5)
    assert _order(mixed.rank({"Goal"}, exclude=["Placing"], parser=parser)) == ["Motion", "Change_operational_state"]
    assert _order(mixed.rank({"Goal"}, exclude=["Motion"], parser=parser))[0] == "Change_operational_state"


def test_soft_roles_shift_to_the_second_choice_once_its_only_frame_is_refused():
    # one span, Entity (only frame A has it) likelier than Theme (frames B and C)
    instances = ((("A", frozenset({"Entity"})),) * 5 + (("B", frozenset({"Theme"})),) * 3
                 + (("C", frozenset({"Theme", "Goal"})),) * 1 + (("D", frozenset({"Goal"})),) * 4)
    ranker = TaskRanker(instances, parser_weight=0.0, relax=False)
    soft = [{"Entity": 0.8, "Theme": 0.2}]
    assert _order(ranker.rank({"Entity"}, parser={}, soft=soft))[0] == "A"
    after = ranker.rank({"Entity"}, exclude=["A"], parser={}, soft=soft)
    # the hard path drops Entity and falls back to frequency (D first); the soft one keeps the Theme
    assert _order(after) == ["B", "C"]
    assert _order(TaskRanker(instances, parser_weight=0.0, relax=False, soft_roles=False)
                  .rank({"Entity"}, exclude=["A"], parser={}))[0] == "D"


def test_new_verbs_are_the_lexical_units_the_corpus_lacks():
    ranker = default_ranker()
    assert ranker.units and not ranker.is_new_verb(sorted(ranker.units)[:1])
    assert ranker.is_new_verb(["zzz-not-a-verb"])
