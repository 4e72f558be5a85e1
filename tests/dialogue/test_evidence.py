"""Evidence for T' beyond the argument-type predictor's best roles: persons the spans leave out."""

from __future__ import annotations

from tcar_asp.corpus import load_corpus
from tcar_asp.dialogue import evidence
from tcar_asp.dialogue.conversation import understanding_for
from tcar_asp.kb.world import load_world


def test_person_words_come_from_the_rules_and_the_world():
    words = evidence.person_words(load_world(None))
    # rules/language.lp's person pronouns and speaker words
    assert {"him", "he", "me"} <= words
    assert "it" not in words and "kitchen" not in words


def test_persons_fill_the_roles_the_corpus_gives_persons():
    roles = evidence.person_roles(load_corpus(), evidence.person_words(None))
    # "bring me", "follow me", "give me": the commonest roles a person fills
    top = [r for r, _ in roles.most_common(3)]
    assert top[0] == "Beneficiary" and "Cotheme" in top and "Theme" not in top


def test_a_person_outside_every_span_adds_a_span_of_person_roles(parser):
    persons = evidence.Persons.of(None)
    text = "keep the same pace as he has"
    with_persons = evidence.role_distributions(parser, text, persons=persons)
    without = evidence.role_distributions(parser, text)
    assert len(with_persons) == len(without) + 1
    assert max(with_persons[-1], key=with_persons[-1].get) == "Beneficiary"
    # a person inside a span the predictor found is not counted twice
    text = "follow him"
    assert len(evidence.role_distributions(parser, text, persons=persons)) == \
        len(evidence.role_distributions(parser, text))


def test_a_mentioned_person_brings_the_person_frames_forward(parser):
    text = "keep the same pace as he has"
    parsed = parser.parse(text)
    assert not parsed.tasks  # no task, no argument: before, T' was the corpus frequency (following 9th)
    ranked = [r.frame for r in understanding_for(parser, parsed).suggestions(0)]
    # "he" fills the roles persons fill: being brought things, being followed
    assert "Cotheme" in ranked[:3] and "Bringing" in ranked[:3]
