"""The trained parser on instructions: task types, arguments attached to their frames, confidences."""

from __future__ import annotations

import math
import pickle

import pytest

from tcar_asp.corpus import load_corpus
from tcar_asp.errors import InputError
from tcar_asp.nlu.parser import Parser


def _args(task):
    return {a.role: a.text for a in task.arguments}


def test_taking_with_theme_and_source(parser):
    parsed = parser.parse("take the book from the table")
    assert [t.frame for t in parsed.tasks] == ["Taking"]
    task = parsed.tasks[0]
    assert task.lexical_unit == "take" and (task.lu_start, task.lu_end) == (0, 1)
    assert _args(task) == {"Theme": "the book", "Source": "from the table"}
    theme = task.argument("Theme")
    assert parsed.tokens[theme.start:theme.end] == ["the", "book"] and theme.head == "book"
    assert task.argument("Source").head == "table"


def test_two_frames_each_with_its_own_arguments(parser):
    parsed = parser.parse("take the mug and bring it to me")
    assert [t.frame for t in parsed.tasks] == ["Taking", "Bringing"]
    take, bring = parsed.tasks
    assert _args(take) == {"Theme": "the mug"}
    assert _args(bring)["Theme"] == "it"
    assert "me" in " ".join(a.text for a in bring.arguments if a.role != "Theme")
    assert all(a.start > bring.lu_start for a in bring.arguments)


def test_confidence_and_alternatives_are_probabilities(parser):
    for text in ("take the mug next to the keyboard", "bring me the book", "go to the kitchen"):
        for task in parser.parse(text).tasks:
            assert 0.0 < task.confidence <= 1.0
            names = [name for name, _ in task.alternatives]
            probs = [p for _, p in task.alternatives]
            assert task.frame not in names and len(set(names)) == len(names)
            assert all(0.0 < p <= task.confidence + 1e-9 for p in probs)
            assert probs == sorted(probs, reverse=True)
            assert task.confidence + sum(probs) <= 1.0 + 1e-6
            for a in task.arguments:
                assert 0.0 < a.confidence <= 1.0 and a.head == a.head.lower()


def test_ambiguous_verb_offers_the_other_reading(parser):
    task = parser.parse("take the mug next to the keyboard").tasks[0]
    other = {"Bringing": "Taking", "Taking": "Bringing"}[task.frame]
    assert other in dict(task.alternatives)


def test_capitals_and_punctuation_do_not_change_the_reading(parser):
    a = parser.parse("go to the kitchen")
    b = parser.parse("Go to the Kitchen!")
    assert [t.frame for t in a.tasks] == [t.frame for t in b.tasks] == ["Motion"]
    assert _args(b.tasks[0]) == {"Goal": "to the Kitchen"}
    assert b.tokens[-1] == "!"


def test_parse_tokens_on_a_huric_command(parser):
    cmd = next(c for c in load_corpus() if c.sentence == "bring the book on the table in the kitchen")
    parsed = parser.parse_tokens(cmd.words)
    assert parsed.tokens == cmd.words
    assert [t.frame for t in parsed.tasks] == ["Bringing"]
    assert parsed.to_json()["tasks"][0]["arguments"]["Theme"].startswith("the book")


def test_argument_types_without_frames(parser):
    args = parser.argument_types("bring the book to the kitchen")
    spans = {a.role: a.text for a in args}
    assert spans.get("Theme") == "the book"
    assert spans.get("Goal") == "to the kitchen"
    assert all(0 <= a.start < a.end for a in args)


def test_empty_input_is_an_input_error(parser):
    for bad in ("", "   ", "\n"):
        with pytest.raises(InputError):
            parser.parse(bad)
        with pytest.raises(InputError):
            parser.argument_types(bad)
    with pytest.raises(InputError):
        parser.parse_tokens([])


def test_parser_survives_pickling(parser):
    again = pickle.loads(pickle.dumps(parser))
    text = "please switch on the tv"
    a, b = parser.parse(text), again.parse(text)
    assert a.to_json() == b.to_json()
    assert math.isclose(a.tasks[0].confidence, b.tasks[0].confidence)


def test_training_in_memory_learns_from_what_it_is_given():
    corpus = load_corpus()
    small = Parser.train(corpus[:150], tune=False)
    assert small.info["commands"] == 150
    known = {f for c in corpus[:150] for f in c.frames for f in [f.name]}
    for task in small.parse("bring the book to the kitchen").tasks:
        assert task.frame in known


def test_the_type_segmenter_tags_every_role_and_the_extractor_lumps_rare_ones(parser):
    roles = {r for rs in parser.roles.values() for r in rs}
    typed = {t[2:] for t in parser.type_tagger.labels if t != "O"}
    lumped = {t[2:] for t in parser.argument_tagger.labels if t != "O"}
    assert typed <= roles and {"Cotheme", "Manner", "Recipient"} <= typed
    assert "ARG" in lumped and {"Theme", "Goal"} <= lumped and len(lumped) < len(typed)


def test_best_labelling_comes_with_its_probability(parser):
    from tcar_asp.nlu import features as F
    from tcar_asp.nlu.pipeline import docs_from_words

    base = F.token_features(docs_from_words([["take", "the", "book", "from", "the", "table"]])[0])
    tags, p = parser.task_tagger.best(base)
    assert tags == parser.task_tagger.tags(base) and 0.0 < p <= 1.0
    assert parser.task_tagger.best([]) == ([], 1.0)


def test_argument_evidence_moves_mass_only_among_the_offered_frames(parser):
    """The frames worth offering share the same mass after rescoring, so the alternatives stay probabilities."""
    from tcar_asp.nlu import features as F
    from tcar_asp.nlu.parser import MIN_ALTERNATIVE, _crf_frames, _frame_labels, _mix
    from tcar_asp.nlu.pipeline import doc_from_text

    for text in ("take the mug next to the keyboard", "take the mug to the table", "go to the kitchen"):
        doc, _ = doc_from_text(text)
        base = F.token_features(doc)
        span = (0, 1)
        crf = _crf_frames(parser.task_tagger.marginals(base), *span, _frame_labels(parser.task_tagger.labels))
        clf = parser.frame_classifier.distribution(F.sentence_features(doc, base, span, [span]))
        before = _mix(crf, clf, parser.classifier_weight)
        after = parser._with_argument_evidence(doc, base, span, [span], before)
        offered = [f for f, q in before.items() if q >= MIN_ALTERNATIVE]
        assert set(after) == set(before) and math.isclose(sum(after.values()), 1.0, rel_tol=1e-6)
        assert math.isclose(sum(after[f] for f in offered), sum(before[f] for f in offered), rel_tol=1e-6)
        assert all(after[f] == q for f, q in before.items() if f not in offered)


def test_an_untagged_command_falls_back_on_the_catalogue_verb_the_tagger_likes_best():
    """When the tagger leaves every token outside, a catalogue verb it learned becomes the task's span."""
    from tcar_asp.nlu.parser import _lexicon_span

    def token(lemma, pos):
        return {"lemma": lemma, "pos": pos}

    def outside(p_in):
        return {"O": 1 - p_in, "B-X": p_in}
    base = [token("please", "INTJ"), token("let", "VERB"), token("go", "VERB"), token("of", "ADP"), token("it", "PRON")]
    learned = frozenset({("let", "go"), ("go",), ("be",)})
    assert _lexicon_span(base, [outside(0.0), outside(0.2), outside(0.1), outside(0), outside(0)], learned) == [(1, 3)]
    assert _lexicon_span(base, [outside(0.0), outside(0.1), outside(0.3), outside(0), outside(0)], learned) == [(2, 3)]
    # a catalogue verb the tagger never learned is the dialogue's to ask about
    assert _lexicon_span(base, [outside(0.0), outside(0.2), outside(0.1), outside(0), outside(0)],
                         frozenset({("go",)})) == [(2, 3)]
    assert _lexicon_span(base, [outside(0.1)] * 5, frozenset()) == []
    # "be" is a catalogue unit, but only as an auxiliary here: a statement is not a command
    assert _lexicon_span([token("kitchen", "NOUN"), token("be", "AUX"), token("nice", "ADJ")], [outside(0.1)] * 3,
                         learned) == []
    # ... but one that asks ("where is bob") is a request to be told
    assert _lexicon_span([token("where", "SCONJ"), token("be", "AUX"), token("bob", "PROPN")], [outside(0.1)] * 3,
                         learned, frozenset({1})) == [(1, 2)]


def test_an_auxiliary_counts_for_the_fallback_only_where_it_asks():
    from tcar_asp.nlu.parser import _question_copulas
    from tcar_asp.nlu.pipeline import doc_from_text

    def asking(text):
        doc, _ = doc_from_text(text)
        return [doc[i].lower_ for i in sorted(_question_copulas(doc))]
    assert asking("where is bob") == ["is"]
    assert asking("which cup is mine") == ["is"]
    assert asking("is the fridge open") == ["is"]
    assert asking("are there any apples") == ["are"]
    assert asking("the kitchen is nice") == []
    assert asking("there is a mug in the kitchen") == []
    assert asking("take the mug") == []
    # ... also one asked as the complement of a verb ("tell me where the book is", "do you know where the keys
    # are": "no task found"); a clause said so with its subject after it is no question
    assert asking("can you tell me where the book is") == ["is"]
    assert asking("do you know where the keys are") == ["are"]
    assert asking("i think the kitchen is nice") == []


def test_a_question_the_tagger_misses_is_still_a_request_to_be_told(parser):
    """"where is bob" (HuRIC asks where things are, hardly where people are) was "no task found", and the
    dialogue then asked whether it was like bringing; a statement still evokes nothing."""
    from tcar_asp import catalogue

    parsed = parser.parse("where is bob")
    assert [t.lexical_unit for t in parsed.tasks] == ["is"]
    assert catalogue.frames()[parsed.tasks[0].frame].kind == "informational"
    assert parser.parse("the kitchen is nice").tasks == []
    parsed = parser.parse("can you tell me where the book is")
    assert [(t.lexical_unit, t.frame) for t in parsed.tasks] == [("is", "Being_located")]


def test_the_parser_knows_the_units_it_learned(parser):
    assert {("take",), ("bring",), ("turn",)} <= parser.units
    assert parser.parse("the kitchen is nice").tasks == [] and parser.parse("thank you").tasks == []


def test_a_learned_catalogue_verb_conjoined_to_a_task_verb_is_a_task_span():
    """The tagger may leave "open" outside after a long first clause; conjoined to a task's verb, it is one."""
    from tcar_asp.nlu.parser import _conjoined_units
    from tcar_asp.nlu.pipeline import docs_from_words

    words = "go in front of the main door and open it".split()
    doc = docs_from_words([words])[0]
    lemmas = [t.lemma_.lower() for t in doc]
    none = frozenset()
    assert doc[8].dep_ == "conj" and doc[8].head.i == 0  # the analysis the rule reads
    assert _conjoined_units(doc, lemmas, [(0, 1)], frozenset({("open",), ("go",)}), none) == [(8, 9)]
    assert _conjoined_units(doc, lemmas, [(0, 1), (8, 9)], frozenset({("open",)}), none) == []  # already a task
    assert _conjoined_units(doc, lemmas, [(0, 1)], frozenset({("go",)}), none) == []  # never learned as a unit
    assert _conjoined_units(doc, lemmas, [], frozenset({("open",)}), none) == []  # conjoined to no task


def test_a_learned_catalogue_verb_after_a_word_leading_a_clause_is_a_task_span():
    """"go to the kitchen then come back": spaCy's "come" a dep of "go", said after a word of the catalogue's
    [ordering]; without the word it is no task's."""
    from tcar_asp.nlu.parser import _conjoined_units
    from tcar_asp.nlu.pipeline import docs_from_words

    doc = docs_from_words(["go to the kitchen then come back".split()])[0]
    lemmas = [t.lemma_.lower() for t in doc]
    assert doc[5].dep_ != "conj" and doc[5].head.i == 0  # the analysis the rule reads
    learned = frozenset({("come",), ("go",)})
    assert _conjoined_units(doc, lemmas, [(0, 1)], learned, frozenset({"then"})) == [(5, 6)]
    assert _conjoined_units(doc, lemmas, [(0, 1)], learned, frozenset()) == []


def test_a_copula_of_a_clause_a_wh_adverb_opens_is_a_task_span():
    """"go to the table where the book is": spaCy hangs the clause on "go" (advcl) or on "room" (relcl); its copula,
    with a subject of its own, is the task the rules read which place by (world.lp where_clause/4)."""
    from tcar_asp.nlu.parser import _relative_copulas
    from tcar_asp.nlu.pipeline import docs_from_words

    learned = frozenset({("be",)})
    for words, at in (("go to the table where the book is", 7), ("go to the room where alice is", 6)):
        doc = docs_from_words([words.split()])[0]
        lemmas = [t.lemma_.lower() for t in doc]
        assert doc[at].dep_ in ("advcl", "relcl")  # the analysis the rule reads
        assert _relative_copulas(doc, lemmas, [(0, 1)], learned) == [(at, at + 1)]
        assert _relative_copulas(doc, lemmas, [(0, 1), (at, at + 1)], learned) == []  # already a task
        assert _relative_copulas(doc, lemmas, [(0, 1)], frozenset()) == []  # never learned as a unit
    # no clause, or one a relative pronoun opens ("the mug that is not red": the mug's description)
    for words in ("the book is on the table", "bring me the mug that is not red"):
        doc = docs_from_words([words.split()])[0]
        assert _relative_copulas(doc, [t.lemma_.lower() for t in doc], [(0, 1)], learned) == []


def test_a_conjoined_copula_is_a_task_span_only_with_a_subject_of_its_own():
    """"the tv is on and the radio is off": the second "is" (spaCy's conj of the first); "be careful", said to the
    robot, is no task's (nlu/unattended.py says it is left out)."""
    from tcar_asp.nlu.parser import _conjoined_units
    from tcar_asp.nlu.pipeline import docs_from_words

    learned, none = frozenset({("be",)}), frozenset()
    doc = docs_from_words(["the tv is on and the radio is off".split()])[0]
    assert _conjoined_units(doc, [t.lemma_.lower() for t in doc], [(2, 3)], learned, none) == [(7, 8)]
    doc = docs_from_words(["bring me the mug but be careful".split()])[0]
    assert doc[5].dep_ == "conj" and doc[5].pos_ == "AUX"  # the analysis the rule reads
    assert _conjoined_units(doc, [t.lemma_.lower() for t in doc], [(0, 1)], learned, none) == []


def test_two_noun_phrases_of_the_verb_are_two_arguments(parser):
    """"is the kitchen a room": spaCy's subject and attribute of the copula, which the extractor runs together."""
    task, = parser.parse("is the kitchen a room").tasks
    assert sorted(a.text for a in task.arguments) == ["a room", "the kitchen"]
    assert len({a.role for a in task.arguments}) == 2


@pytest.mark.parametrize("text, parts", [("bring me both of the mugs", ["both of the mugs", "me"]),
                                         ("is the book a mug", ["a mug", "the book"])])
def test_an_apposition_spacy_hangs_on_a_phrase_of_the_verb_is_an_argument_of_its_own(parser, text, parts):
    """spaCy reads "both" as an apposition of "me", "a mug" of "the book"; the extractor runs them together."""
    task, = parser.parse(text).tasks
    assert sorted(a.text for a in task.arguments) == parts
    assert len({a.role for a in task.arguments}) == 2


def test_the_cut_at_an_apposition_needs_the_verbs_phrase():
    """The apposition is cut off only a phrase hung on the task's verb, at the apposition's first word."""
    from tcar_asp.nlu.parser import _verb_phrases
    from tcar_asp.nlu.pipeline import doc_from_text

    doc, _ = doc_from_text("bring me both of the mugs")
    assert [t.dep_ for t in doc][1:3] == ["dobj", "appos"]  # spaCy's reading, which the cut answers
    assert _verb_phrases(doc, (1, 6, "x"), doc[0]) == [(1, 2, "x"), (2, 6, "x")]
    assert _verb_phrases(doc, (1, 6, "x"), doc[3]) == [(1, 6, "x")]  # not the verb's phrase
    assert _verb_phrases(doc, (2, 6, "x"), doc[0]) == [(2, 6, "x")]  # the apposition alone


def test_an_argument_neither_starts_nor_ends_with_an_interjection_or_punctuation(parser):
    """None of HuRIC's arguments does; the extractor had given "find it please" the argument "it please", headed by
    "please" ("There is no please in this world.")."""
    from tcar_asp.nlu.parser import _trimmed
    from tcar_asp.nlu.pipeline import docs_from_words

    doc = docs_from_words([["find", "it", "please", "."]])[0]
    assert doc[2].pos_ == "INTJ"
    assert _trimmed(doc, [(1, 4, "ARG"), (2, 4, "ARG")]) == [(1, 2, "ARG")]
    task = parser.parse("Find it please.").tasks[0]
    assert [(a.text, a.head) for a in task.arguments] == [("it", "it")]


@pytest.mark.parametrize("text, arguments", [
    # an article spaCy makes the phrase's head, and the preposition it hangs on ("There is no the in this world.")
    ("go to the", []),
    ("put it on the", [("Theme", "it")]),
    ("bring me the", [("Beneficiary", "me")]),
    # a conjunction with no clause ("There is no if in this world.")
    ("check if", []),
    # a preposition with no object that is no adverb either ("There is no to in this world.")
    ("bring the mug to", [("Theme", "the mug")]),
    ("take the book from", [("Theme", "the book")]),
    # ... but a particle stays, as does an article that is a noun's, and a preposition that is an adverb too
    ("turn it on", [("Device", "it"), ("Operational_state", "on")]),
    ("go to the kitchen", [("Goal", "to the kitchen")]),
])
def test_an_argument_does_not_end_in_what_was_never_said(parser, text, arguments):
    """parser._dangling: none of HuRIC's gold arguments ends so."""
    [task] = parser.parse(text).tasks
    assert sorted((a.role, a.text) for a in task.arguments) == sorted(arguments)


def test_a_preposition_ends_an_argument_alone_only_where_it_is_an_adverb_too():
    """19 of HuRIC's gold arguments end in a preposition with no object ("turn the tv [on]", "come [behind]"); each
    is in the lemmatizer's adverb index, which "to", "from", "of" and "with" are not."""
    from tcar_asp.corpus import load_corpus
    from tcar_asp.nlu.gold import gold_frames
    from tcar_asp.nlu.parser import _adverbs, _dangling
    from tcar_asp.nlu.pipeline import docs_from_words

    assert {"on", "behind", "in", "off"} <= _adverbs() and not {"to", "from", "of", "with"} & _adverbs()
    corpus = load_corpus()
    docs = docs_from_words([c.words for c in corpus])
    alone = [d[e.end - 1].lower_ for c, d in zip(corpus, docs) for f in gold_frames(c) for e in f.elements
             if d[e.end - 1].tag_ == "IN" and not any(d[e.end - 1].children)]
    assert len(alone) == 19 and set(alone) <= _adverbs()
    assert not any(_dangling(d, e.start, e.end) for c, d in zip(corpus, docs) for f in gold_frames(c)
                   for e in f.elements)


def test_an_argument_neither_starts_nor_ends_with_a_courtesy(parser):
    """The catalogue's [courtesy]: "take the book thanks" had the Goal "thanks" ("There are no thanks in this
    world."), "bring me the mug thank you" the Theme "the mug thank you" (spaCy tags neither an interjection)."""
    from tcar_asp import catalogue
    from tcar_asp.nlu.parser import _trimmed
    from tcar_asp.nlu.pipeline import docs_from_words

    assert {("thanks",), ("thank", "you")} <= catalogue.courtesy()
    doc = docs_from_words([["bring", "me", "the", "mug", "thank", "you"]])[0]
    assert _trimmed(doc, [(2, 6, "ARG"), (4, 6, "ARG")]) == [(2, 4, "ARG")]
    for text, arguments in [("take the book thanks", [("Theme", "the book")]),
                            ("bring me the mug thank you", [("Beneficiary", "me"), ("Theme", "the mug")])]:
        [task] = parser.parse(text).tasks
        assert [(a.role, a.text) for a in task.arguments] == arguments, text
