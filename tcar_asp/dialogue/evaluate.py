"""``tcar-asp eval dialogue``: questions asked until the intended task type is reached, tcar vs WordNet.

Every instruction of ``frames/dialogue-eval.toml`` is parsed by the cached
parser (trained on the bundled HuRIC corpus, which holds none of them) and
talked through with a simulated participant who says yes only to the
intended task type, under two policies, each for tcar's ranking T' and for
the WordNet baseline (task types by WordNet similarity of their commonest
training verbs to the instruction's verb):

* real policy (the keys ``tcar_questions``, ``wordnet_questions``,
  ``resolved``): the conversation as the robot runs it, in the evaluation's
  world (``world`` in dialogue-eval.toml): a prediction is verified only when
  its confidence is below the threshold (or its verb is new, if so
  configured); otherwise the logic program picks among the parser's readings
  the one that makes sense in the world, and nobody is asked.  A confident
  wrong reading is therefore NOT resolved.  Resolved: the frame the robot
  finally acts on is the intended one.
* always verify (``*_always_verify``): the paper's protocol, every initial
  prediction verified (one mandatory question), then the suggestions.

Counted: the verification and each suggestion one question; a clarification
none.  The logic program's own questions (a missing element, which of
several things) are reported apart (``other_questions``).
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, NamedTuple, Sequence

from .. import config
from ..catalogue import read_toml
from ..errors import InputError
from ..figures import png_path, pyplot, save_png
from ..outcome import Outcome
from ..tasks import ParsedInstruction, Task
from .answers import classify
from .participant import SimulatedParticipant
from .strategy import TaskRanker, default_ranker
from .understanding import ASK, TaskUnderstanding, listed_unit

SETS = ("novel", "ambiguous")
#: Every prediction is verified in the paper's protocol: a threshold no confidence reaches.
VERIFY_ALL = 1.01


@dataclass
class Item:
    instruction: str
    intended: str
    paper_prediction: str | None = None
    #: The verb the paper marks as novel: kept out of the parser's training data (see held_out_parser).
    verb: str | None = None


@dataclass
class Dialogue:
    """How one strategy fared on one instruction."""

    questions: int = 0
    resolved: bool = False
    asked: list[str] = field(default_factory=list)  # the frames asked about, in order
    settled: str | None = None
    other_questions: int = 0  # the logic program's (missing element, which individual)
    status: str | None = None


def eval_file() -> Path:
    return config.frames_dir() / "dialogue-eval.toml"


def eval_world(path: Path | None = None) -> Path:
    """The world the real policy runs in: ``world`` of dialogue-eval.toml, relative to kb/worlds/."""
    name = read_toml(path or eval_file()).get("world")
    if not name:
        raise InputError("dialogue-eval.toml: no world given (world = \"FILE.ttl\" under kb/worlds/)")
    return config.kb_dir() / "worlds" / str(name)


def load_sets(path: Path | None = None) -> dict[str, list[Item]]:
    data = read_toml(path or eval_file())
    try:
        return {name: [Item(e["instruction"], e["intended"], e.get("paper_prediction"), e.get("verb"))
                       for e in data.get(name, [])] for name in SETS}
    except (KeyError, TypeError) as err:
        raise InputError(f"dialogue-eval.toml: every entry needs instruction and intended ({err})") from None


def evoked_by(command, verbs: set[str]) -> bool:
    """Whether one of ``verbs`` (lemmas) is the lexical unit of a frame of the corpus command."""
    lemma = {t.id: t.lemma.lower() for t in command.tokens}
    return any(" ".join(lemma.get(i, "") for i in f.lexical_unit) in verbs for f in command.frames)


class HeldOut(NamedTuple):
    """The novel set's parser and T', and how many corpus commands their training left out."""

    parser: object
    ranker: TaskRanker
    left_out: int


def held_out_parser(verbs: set[str], progress: bool = True) -> HeldOut:
    """A parser and a T' that never saw ``verbs`` evoke a frame.

    The paper's novel verbs are novel to its parser; HuRIC 2.1 has some of them
    (drop, release, grasp), so a parser trained on all of it is not in the
    condition the table tests.  Trained like the cached parser (c1/c2 tuned on
    its own training commands) and cached beside it, keyed by the parser's
    model key and the verbs.
    """
    import hashlib

    from ..corpus import load_corpus
    from ..nlu import cache
    from ..nlu.parser import Parser

    corpus = load_corpus()
    train = [c for c in corpus if not evoked_by(c, verbs)]
    named = ", ".join(sorted(verbs))
    digest = hashlib.sha256(" ".join(sorted(verbs)).encode()).hexdigest()[:12]

    def build():
        parser = Parser.train(train, progress=progress)
        parser.info["held_out_verbs"] = sorted(verbs)
        return parser

    parser = cache.load_or_build(
        config.cache_dir() / "eval-dialogue" / f"parser-{cache.model_key()}-{digest}.pkl", build,
        f"tcar-asp: training a parser without the verbs {named} (once; about a minute)" if progress else "")
    return HeldOut(parser, TaskRanker.from_commands(train), len(corpus) - len(train))


def run_dialogue(understanding: TaskUnderstanding, participant: SimulatedParticipant,
                 parsed: ParsedInstruction, intended: str, limit: int = 50) -> Dialogue:
    """Drive the task-type questions with the participant; count as the protocol says."""
    result = Dialogue()
    move = understanding.start()
    while move.event == ASK and move.question is not None and len(result.asked) < limit:
        q = move.question
        if q.kind != "clarify":
            result.questions += 1
            if q.frame:
                result.asked.append(q.frame)
        reply = participant(q, Outcome(parsed.text, "needs_input", tasks=list(parsed.tasks), question=q))
        if reply is None:
            break
        move = understanding.answer(classify(reply))
    result.settled = understanding.settled.get(0)
    result.resolved = result.settled == intended
    return result


def _verb(parsed: ParsedInstruction) -> str:
    """The instruction's verb for WordNet: the first task's lexical unit (lemmas), else the first verb."""
    from .conversation import _analysis, _first_verb

    if parsed.tasks and parsed.tasks[0].lu_start >= 0 and parsed.lemmas:
        t = parsed.tasks[0]
        return "_".join(parsed.lemmas[t.lu_start:t.lu_end])
    doc = _analysis(parsed.text)
    start, _ = _first_verb(doc)
    return doc[start].lemma_.lower() if doc is not None and len(doc) else ""


def _wordnet_suggester(ranker, verb: str) -> Callable[[int, Sequence[str]], list[str]]:
    words = [verb] + verb.split("_")

    def suggest(_task: int, exclude: Sequence[str]) -> list[str]:
        known = next((w for w in words if ranker.wordnet.synsets(w)), verb)
        return [r.frame for r in ranker.rank(known, exclude=exclude)]

    return suggest


def real_dialogue(parser, item: Item, ranker: TaskRanker, world, suggester=None,
                  verify_new_verbs: bool | None = None) -> Dialogue:
    """The conversation as the robot runs it (threshold policy, world), with the simulated participant."""
    from .conversation import TASK_KINDS, Conversation

    participant = SimulatedParticipant([Task(item.intended, "", 1.0)])
    conv = Conversation(world.copy(), parser, ranker=ranker, execute=False, suggester=suggester,
                        verify_new_verbs=verify_new_verbs)
    result = Dialogue()

    def answer(question, outcome):
        if question.kind in TASK_KINDS and question.kind != "clarify":
            result.questions += 1
            if question.frame:
                result.asked.append(question.frame)
        elif question.kind not in TASK_KINDS:
            result.other_questions += 1
        return participant(question, outcome)

    out = conv.run(item.instruction, answer)
    result.settled = out.tasks[0].frame if out.tasks else None
    result.resolved = result.settled == item.intended
    result.status = out.status
    return result


def evaluate(parser, items: Sequence[Item], ranker: TaskRanker, wordnet=None, world=None,
             progress: Callable[[], None] = lambda: None) -> dict:
    """One set: per instruction and in total, for tcar's strategy and (if given) the WordNet baseline."""
    from .conversation import understanding_for

    rows = []
    for item in items:
        parsed = parser.parse(item.instruction)
        gold = [Task(item.intended, "", 1.0)]
        always = run_dialogue(understanding_for(parser, parsed, ranker, VERIFY_ALL, world=world),
                              SimulatedParticipant(gold), parsed, item.intended)
        row = {"instruction": item.instruction, "intended": item.intended,
               "paper_prediction": item.paper_prediction,
               "initial_prediction": parsed.tasks[0].frame if parsed.tasks else None,
               "confidence": parsed.tasks[0].confidence if parsed.tasks else None,
               "tasks_found": len(parsed.tasks),
               "argument_types": sorted({a.role for a in parser.argument_types(item.instruction)}),
               "tcar_questions_always_verify": always.questions, "tcar_resolved_always_verify": always.resolved,
               "tcar_asked_always_verify": always.asked}
        if world is not None:
            real = real_dialogue(parser, item, ranker, world)
            row |= {"tcar_questions": real.questions, "tcar_resolved": real.resolved,
                    "tcar_settled": real.settled, "tcar_status": real.status,
                    "tcar_other_questions": real.other_questions}
        if wordnet is not None:
            verb = item.verb or _verb(parsed)
            base = TaskUnderstanding(parsed, [], ranker, VERIFY_ALL, offer_teaching=False,
                                     suggester=_wordnet_suggester(wordnet, verb))
            wn = run_dialogue(base, SimulatedParticipant(gold), parsed, item.intended)
            row |= {"verb": verb, "wordnet_questions_always_verify": wn.questions,
                    "wordnet_resolved_always_verify": wn.resolved, "wordnet_asked_always_verify": wn.asked}
            if world is not None:
                wreal = real_dialogue(parser, item, ranker, world,
                                      suggester=lambda p: _wordnet_suggester(wordnet, item.verb or _verb(p)))
                row |= {"wordnet_questions": wreal.questions, "wordnet_resolved": wreal.resolved,
                        "wordnet_settled": wreal.settled}
        rows.append(row)
        progress()

    def total(key: str):
        return sum(r[key] for r in rows) if rows and key in rows[0] else None

    return {"instructions": len(rows),
            "tcar_questions": total("tcar_questions"), "resolved": total("tcar_resolved"),
            "tcar_other_questions": total("tcar_other_questions"),
            "wordnet_questions": total("wordnet_questions"), "wordnet_resolved": total("wordnet_resolved"),
            "tcar_questions_always_verify": total("tcar_questions_always_verify"),
            "resolved_always_verify": total("tcar_resolved_always_verify"),
            "wordnet_questions_always_verify": total("wordnet_questions_always_verify"),
            "wordnet_resolved_always_verify": total("wordnet_resolved_always_verify"),
            "per_instruction": rows}


#: Rankings compared by the cross-validation: the paper's counts, two mixtures, the parser alone, the
#: product; then the soft argument types (``head_weight``: weight of the head's verb-free role counts)
#: and the parser's frame distribution at a verb it left untagged (``verb_frames``).
HARD = {"soft_roles": False}
VARIANTS = {"paper": {"combine": "mix", "parser_weight": 0.0, "generalise": False} | HARD,
            "mix-0.5": {"combine": "mix", "parser_weight": 0.5, "generalise": False} | HARD,
            "mix-0.9": {"combine": "mix", "parser_weight": 0.9, "generalise": False} | HARD,
            "parser": {"combine": "mix", "parser_weight": 1.0, "generalise": False} | HARD,
            "product": {"combine": "product", "generalise": False} | HARD,
            "paper-generalised": {"combine": "mix", "parser_weight": 0.0, "generalise": True} | HARD,
            "product-generalised": {"combine": "product", "generalise": True} | HARD,
            "mix-0.5-generalised": {"combine": "mix", "parser_weight": 0.5} | HARD,
            "soft-h0": {"parser_weight": 0.5, "head_weight": 0.0},
            "soft-h0.5": {"parser_weight": 0.5, "head_weight": 0.5},
            "soft-h1": {"parser_weight": 0.5, "head_weight": 1.0},
            "soft-h0.5-w0.3": {"parser_weight": 0.3, "head_weight": 0.5},
            "soft-h0.5-w0.7": {"parser_weight": 0.7, "head_weight": 0.5},
            "soft-h0.5+verb": {"parser_weight": 0.5, "head_weight": 0.5, "verb_frames": True},
            "mix-0.5-generalised+verb": {"combine": "mix", "parser_weight": 0.5, "verb_frames": True} | HARD,
            "soft-h0.5+verb+persons": {"parser_weight": 0.5, "head_weight": 0.5, "verb_frames": True,
                                       "persons": True}}
#: Options of a variant that are not the ranker's.
EVIDENCE_OPTIONS = ("head_weight", "verb_frames", "persons")


def questions_needed(ranker: TaskRanker, at_p: set[str], dist: dict[str, float], initial: str | None,
                     gold: str, soft=None) -> int | None:
    """Questions until ``gold`` under the protocol (verification, then T'); None when never suggested."""
    if initial == gold:
        return 1
    order = [r.frame for r in ranker.rank(at_p, exclude=[initial] if initial else [], parser=dist, soft=soft)]
    if gold not in order:
        return None
    return (1 if initial else 0) + order.index(gold) + 1


def validate(commands: Sequence, folds: int = 2, seed: int = 0, variants: dict[str, dict] | None = None,
             progress: Callable[[], None] = lambda: None) -> dict:
    """Cross-validated on the corpus: how each ranking does on the parser's own mistakes.

    Each fold's parser (untuned CRFs, for time), AT_D, head role counts and
    lexical units come from the other folds; every gold frame whose span the
    held-out parse labels with another frame (or misses) is one trial of the
    dialogue strategy.  This chooses the ranking on data that is not the
    evaluation's.  Every matched prediction also enters the verification
    table: its confidence, whether it is right, whether its verb is new.
    """
    from ..nlu.gold import gold_frames
    from ..nlu.parser import Parser
    from ..nlu.pipeline import docs_from_words
    from ..nlu.tagging import folds as make_folds
    from . import evidence
    from .strategy import lexical_unit_lemmas, parser_distribution

    commands = list(commands)
    variants = variants or VARIANTS
    totals = {name: [0, 0] for name in variants}  # questions, resolved
    trials = 0
    # matched predictions: confidence, right frame, new verb, new verb the frame's catalogue units do not list
    confidences: list[tuple[float, bool, bool, bool]] = []
    for test in make_folds(len(commands), folds, seed):
        held = set(test)
        train = [c for i, c in enumerate(commands) if i not in held]
        parser = Parser.train(train, tune=False, seed=seed)
        rankers = {name: TaskRanker.from_commands(train, **{k: v for k, v in kw.items()
                                                            if k not in EVIDENCE_OPTIONS})
                   for name, kw in variants.items()}
        heads = evidence.head_roles(train)
        persons = evidence.Persons.of(None, train)  # the default world's person words, the fold's roles
        units = lexical_unit_lemmas(train)
        known = {f for f, _ in next(iter(rankers.values())).instances}
        for i in test:
            doc = docs_from_words([commands[i].words])[0]
            predicted = parser.frames(doc)
            at_p = {role for _, _, role, _ in parser.element_spans(doc)}
            soft = {(hw, ps): evidence.role_distributions(parser, "", doc, heads, hw, persons if ps else None)
                    for hw, ps in {(kw["head_weight"], bool(kw.get("persons")))
                                   for kw in variants.values() if "head_weight" in kw}}
            for g in gold_frames(commands[i]):
                p = next((x for x in predicted if x.start < g.end and g.start < x.end), None)
                if p is not None:
                    lemmas = [t.lemma_.lower() for t in doc[p.start:p.end]]
                    new = " ".join(lemmas) not in units
                    confidences.append((p.confidence, p.name == g.name, new,
                                        new and not listed_unit(p.name, lemmas)))
                if g.name not in known or (p is not None and p.name == g.name):
                    continue
                trials += 1
                dist = parser_distribution(p.name, p.confidence, p.alternatives) if p else {}
                at_verb = evidence.frames_at(parser, "", (g.start, g.end), doc) if p is None else {}
                for w, ranker in rankers.items():
                    kw = variants[w]
                    n = questions_needed(ranker, at_p, at_verb if kw.get("verb_frames") and p is None else dist,
                                         p.name if p else None, g.name,
                                         soft.get((kw.get("head_weight"), bool(kw.get("persons")))))
                    if n is not None:
                        totals[w][0] += n
                        totals[w][1] += 1
        progress()
    return {"folds": folds, "seed": seed, "trials": trials,
            "rankings": {name: {"questions": q, "resolved": r, "mean": round(q / r, 3) if r else None}
                         for name, (q, r) in totals.items()},
            "thresholds": threshold_table([(c, ok) for c, ok, _, _ in confidences]),
            "thresholds_or_new_verb": threshold_table([(0.0 if new else c, ok) for c, ok, new, _ in confidences]),
            "thresholds_or_unlisted_new_verb": threshold_table([(0.0 if unlisted else c, ok)
                                                                for c, ok, _, unlisted in confidences]),
            "new_verbs": {"predictions": sum(new for _, _, new, _ in confidences),
                          "wrong": sum(new and not ok for _, ok, new, _ in confidences),
                          "unlisted": sum(u for _, _, _, u in confidences),
                          "unlisted_wrong": sum(u and not ok for _, ok, _, u in confidences)}}


def threshold_table(confidences: Sequence[tuple[float, bool]],
                    thresholds: Sequence[float] = (0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9)) -> dict:
    """Per threshold: the share of right predictions verified for nothing and of wrong ones caught."""
    right = [c for c, ok in confidences if ok]
    wrong = [c for c, ok in confidences if not ok]
    return {str(t): {"needless": round(sum(c < t for c in right) / len(right), 3) if right else None,
                     "caught": round(sum(c < t for c in wrong) / len(wrong), 3) if wrong else None}
            for t in thresholds} | {"right": len(right), "wrong": len(wrong)}


def _wordnet():
    from . import wordnet_baseline as wb

    if not wb.available():
        return None, f"WordNet baseline skipped: no WordNet dictionary files in {wb.wordnet_dir()} " \
                     "(apt-get install wordnet-base, or set TCAR_ASP_WORDNET)"
    return wb.WordNetRanker.from_corpus(), None


def register_eval(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("dialogue", help="questions needed for novel and ambiguous verbs, tcar vs WordNet",
                       description=__doc__.split("\n\n", 1)[1] if __doc__ else None,
                       formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")
    p.add_argument("--plot", metavar="FILE.png", help="draw the paper's bar chart into FILE.png")
    p.add_argument("--validate", metavar="FOLDS", type=int, default=0,
                   help="also cross-validate the ranking and the confidence threshold on the corpus "
                        "(trains FOLDS parsers; slow)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..nlu.parser import Parser
    from tqdm import tqdm

    from ..kb.world import load_world

    plot_path = png_path(args.plot) if args.plot else None  # refused before the evaluation runs
    sets = load_sets()
    world = load_world(eval_world())
    parser = Parser.load(progress=not args.json)
    ranker = default_ranker()
    verbs = {i.verb.lower() for i in sets["novel"] if i.verb}
    held_out = held_out_parser(verbs, progress=not args.json) if verbs else None
    wordnet, note = _wordnet()
    #: (result key, instruction set, parser, ranker)
    runs = [(name, name, parser, ranker) for name in SETS]
    if held_out is not None:
        runs = [("novel", "novel", held_out.parser, held_out.ranker), ("ambiguous", "ambiguous", parser, ranker),
                ("novel_verbs_seen", "novel", parser, ranker)]
    results: dict = {}
    with tqdm(total=sum(len(sets[s]) for _, s, _, _ in runs), desc="dialogues", unit="instruction",
              leave=False, disable=args.json or not sys.stderr.isatty()) as bar:
        for key, set_name, p, r in runs:
            results[key] = evaluate(p, sets[set_name], r, wordnet, world, progress=bar.update)
    from .conversation import confidence_threshold, verify_new_verbs_setting

    results["protocol"] = {
        "policies": {
            "real": "keys tcar_questions, wordnet_questions, resolved: the conversation as the robot runs it in "
                    f"the world {eval_world().name}; a prediction is verified only below confidence "
                    f"{confidence_threshold()}" + _new_verb_words(verify_new_verbs_setting()) +
                    "; otherwise the logic program chooses among the parser's readings; resolved = the frame "
                    "acted on is the intended one (a confident wrong reading is unresolved)",
            "always_verify": "keys *_always_verify: the paper's protocol, every initial prediction verified "
                             "(one mandatory question), then suggestions",
        },
        "acceptance": "issue 5's targets (novel <= 20, ambiguous <= 9, every instruction resolved) are checked "
                      "against the real policy's tcar_questions and resolved",
        "counted": "verification and each suggestion one question; clarifications none; the logic program's "
                   "questions apart (tcar_other_questions)",
        "participant": "simulated; yes only to the intended task type; no other words",
        "novel_parser": None if held_out is None else
            f"the novel set (key novel) is run with a parser and T' trained without the {held_out.left_out} corpus "
            f"commands in which one of its verbs ({', '.join(sorted(verbs))}) evokes a frame, so that every "
            "verb is new to the parser, as in the paper; key novel_verbs_seen: the same set with the parser "
            "trained on the whole corpus",
        "tcar_ranking": f"argument types AT_P against AT_D, relation {ranker.relation}, backoff {ranker.backoff}, "
                        f"parser weight {ranker.parser_weight}, soft roles {ranker.soft_roles}, generalise "
                        f"{ranker.generalise}",
        "wordnet": None if wordnet is None else f"{wordnet.measure} similarity, best over senses, "
                                                "to each task's 3 commonest training verbs",
        "parser": parser.info,
        "novel_parser_info": None if held_out is None else held_out.parser.info,
    }
    if note:
        results["note"] = note
    if args.validate:
        if args.validate < 2:
            raise InputError(f"--validate needs at least 2 folds (got {args.validate})")
        from ..corpus import load_corpus

        results["validation"] = validate(load_corpus(), folds=args.validate)
    if plot_path is not None:
        plot(results, plot_path)
    if args.json:
        print(json.dumps(results, indent=2, ensure_ascii=False))
    else:
        print(report(results))
    return 0


def _new_verb_words(policy: str) -> str:
    """How the protocol says which confident predictions at a new verb are verified too."""
    return {"all": " or at a verb new to the corpus",
            "unlisted": " or at a verb new to the corpus that the predicted frame's catalogue lexical units "
                        "do not list"}.get(policy, "")


def report(results: dict) -> str:
    lines = []
    for name in [n for n in ("novel", "novel_verbs_seen", "ambiguous") if n in results]:
        r = results[name]
        n = r["instructions"]
        lines.append(f"{name}: real policy: tcar {r['tcar_questions']} questions, {r['resolved']}/{n} resolved"
                     + (f"; WordNet {r['wordnet_questions']}, {r['wordnet_resolved']}/{n}"
                        if r["wordnet_questions"] is not None else ""))
        lines.append(f"{' ' * len(name)}  always verify: tcar {r['tcar_questions_always_verify']} questions, "
                     f"{r['resolved_always_verify']}/{n} resolved"
                     + (f"; WordNet {r['wordnet_questions_always_verify']}, {r['wordnet_resolved_always_verify']}/{n}"
                        if r["wordnet_questions_always_verify"] is not None else ""))
        for row in r["per_instruction"]:
            def cell(prefix: str, suffix: str = "") -> str:
                q = row.get(f"{prefix}_questions{suffix}")
                if q is None:
                    return "-"
                ok = row[f"{prefix}_resolved{suffix}"]
                settled = row.get(f"{prefix}_settled") if not suffix else None
                return f"{q}" + ("" if ok else f" (unresolved{': ' + str(settled) if settled else ''})")
            lines.append(f"  {row['instruction']!r:44} -> {row['intended']:24} initial {str(row['initial_prediction']):24}"
                         f" real: tcar {cell('tcar')}, wordnet {cell('wordnet')};"
                         f" always: tcar {cell('tcar', '_always_verify')}, wordnet {cell('wordnet', '_always_verify')}")
    if results.get("note"):
        lines.append(results["note"])
    return "\n".join(lines)


def _mark_unresolved(ax, rows: Sequence[dict], suffix: str) -> None:
    """An x over each unresolved bar: a confident wrong reading asks nothing, so its bar has no height."""
    for offset, prefix in ((-0.2, "tcar"), (0.2, "wordnet")):
        marks = [(x + offset, r[f"{prefix}_questions{suffix}"] + 0.3) for x, r in enumerate(rows)
                 if r.get(f"{prefix}_questions{suffix}") is not None and not r.get(f"{prefix}_resolved{suffix}")]
        if marks:
            ax.scatter([x for x, _ in marks], [y for _, y in marks], marker="x", color="black", zorder=3)


def plot(results: dict, path: Path) -> None:
    """Two panels as in the paper: questions per instruction, tcar beside WordNet."""
    plt = pyplot()
    fig, axes = plt.subplots(2, 2, figsize=(13, 9), gridspec_kw={"width_ratios": [10, 6]})
    for row_axes, (suffix, title) in zip(axes, (("", "real policy"), ("_always_verify", "always verify"))):
        for ax, name in zip(row_axes, SETS):
            rows = results[name]["per_instruction"]
            xs = range(len(rows))
            tcar = [r.get(f"tcar_questions{suffix}") or 0 for r in rows]
            ax.bar([x - 0.2 for x in xs], tcar, width=0.4, label=f"tcar-asp ({sum(tcar)})",
                   hatch=[("" if r.get(f"tcar_resolved{suffix}") else "//") for r in rows])
            if all(r.get(f"wordnet_questions{suffix}") is not None for r in rows):
                wn = [r[f"wordnet_questions{suffix}"] for r in rows]
                ax.bar([x + 0.2 for x in xs], wn, width=0.4, label=f"WordNet baseline ({sum(wn)})",
                       hatch=[("" if r.get(f"wordnet_resolved{suffix}") else "//") for r in rows])
            _mark_unresolved(ax, rows, suffix)
            ax.set_xticks(list(xs))
            ax.set_xticklabels([r["instruction"] for r in rows], rotation=60, ha="right", fontsize=8)
            ax.set_ylabel("task-type questions")
            ax.set_title(f"{name} instructions, {title} (hatched or x: unresolved)", fontsize=10)
            ax.legend(fontsize=8)
    fig.tight_layout()
    save_png(fig, path)
