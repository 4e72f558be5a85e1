"""The WordNet baseline read from Debian's wordnet-base dictionary files."""

import pytest

from tcar_asp.dialogue import wordnet_baseline as wb

pytestmark = pytest.mark.skipif(not wb.available(), reason="WordNet dictionary files not installed")


def test_similarity_is_one_for_a_shared_sense_and_lower_across_hierarchies():
    net = wb.load_verbnet()
    assert net.word_similarity("grasp", "grasp") == 1.0
    assert net.word_similarity("walk", "go") > net.word_similarity("walk", "open")
    assert 0 < net.word_similarity("walk", "open", "path") < 1
    assert net.word_similarity("walk", "no-such-verb") is None


def test_inflected_forms_come_through_the_exception_list():
    net = wb.load_verbnet()
    assert net.synsets("threw") == net.synsets("throw")


def test_common_verbs_come_from_the_corpus():
    verbs = wb.WordNetRanker.from_corpus().verbs
    assert "bring" in verbs["Bringing"] and "go" in verbs["Motion"]


def test_a_synonym_of_a_task_verb_ranks_that_task_first():
    ranker = wb.WordNetRanker.from_corpus()
    assert ranker.rank("fetch")[0].frame == "Bringing"
    assert "Bringing" not in [r.frame for r in ranker.rank("fetch", exclude=["Bringing"])]
