"""``tcar-asp eval dialogue``: questions asked until the intended task type is reached, tcar vs WordNet.

Protocol (the paper's "Evaluation of the dialogue strategy"): every
instruction of ``frames/dialogue-eval.toml`` is parsed by the cached parser
(trained on the bundled HuRIC corpus, which holds none of them); the initial
prediction is always verified (one mandatory question, whatever its
confidence); if refused, task types are suggested in the order of the
strategy under test until a simulated participant who knows the intended
type says yes.  The mandatory verification and each suggestion count one
question each; a clarification does not count.  An instruction is resolved
when the dialogue settles on the intended type.  The WordNet baseline asks
the same verification, then suggests task types by WordNet similarity of
their commonest training verbs to the instruction's verb.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Sequence

from .. import config
from ..catalogue import read_toml
from ..errors import InputError
from ..outcome import Outcome
from ..tasks import ParsedInstruction, Task
from .answers import classify
from .participant import SimulatedParticipant
from .strategy import TaskRanker, default_ranker
from .understanding import ASK, TaskUnderstanding

SETS = ("novel", "ambiguous")
#: Every prediction is verified in the paper's protocol: a threshold no confidence reaches.
VERIFY_ALL = 1.01


@dataclass
class Item:
    instruction: str
    intended: str
    paper_prediction: str | None = None


@dataclass
class Dialogue:
    """How one strategy fared on one instruction."""

    questions: int = 0
    resolved: bool = False
    asked: list[str] = field(default_factory=list)  # the frames asked about, in order
    settled: str | None = None


def load_sets(path: Path | None = None) -> dict[str, list[Item]]:
    data = read_toml(path or config.frames_dir() / "dialogue-eval.toml")
    try:
        return {name: [Item(e["instruction"], e["intended"], e.get("paper_prediction"))
                       for e in data.get(name, [])] for name in SETS}
    except (KeyError, TypeError) as err:
        raise InputError(f"dialogue-eval.toml: every entry needs instruction and intended ({err})") from None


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


def evaluate(parser, items: Sequence[Item], ranker: TaskRanker, wordnet=None,
             progress: Callable[[], None] = lambda: None) -> dict:
    """One set: per instruction and in total, for tcar's strategy and (if given) the WordNet baseline."""
    from .conversation import understanding_for

    rows = []
    for item in items:
        parsed = parser.parse(item.instruction)
        gold = [Task(item.intended, "", 1.0)]
        tcar = run_dialogue(understanding_for(parser, parsed, ranker, VERIFY_ALL),
                            SimulatedParticipant(gold), parsed, item.intended)
        row = {"instruction": item.instruction, "intended": item.intended,
               "paper_prediction": item.paper_prediction,
               "initial_prediction": parsed.tasks[0].frame if parsed.tasks else None,
               "confidence": parsed.tasks[0].confidence if parsed.tasks else None,
               "tasks_found": len(parsed.tasks),
               "argument_types": sorted({a.role for a in parser.argument_types(item.instruction)}),
               "tcar_questions": tcar.questions, "tcar_resolved": tcar.resolved, "tcar_asked": tcar.asked}
        if wordnet is not None:
            verb = _verb(parsed)
            base = TaskUnderstanding(parsed, [], ranker, VERIFY_ALL, offer_teaching=False,
                                     suggester=_wordnet_suggester(wordnet, verb))
            wn = run_dialogue(base, SimulatedParticipant(gold), parsed, item.intended)
            row |= {"verb": verb, "wordnet_questions": wn.questions, "wordnet_resolved": wn.resolved,
                    "wordnet_asked": wn.asked}
        rows.append(row)
        progress()
    total = {"instructions": len(rows),
             "tcar_questions": sum(r["tcar_questions"] for r in rows),
             "resolved": sum(r["tcar_resolved"] for r in rows),
             "wordnet_questions": sum(r["wordnet_questions"] for r in rows) if wordnet is not None else None,
             "wordnet_resolved": sum(r["wordnet_resolved"] for r in rows) if wordnet is not None else None}
    return total | {"per_instruction": rows}


#: Rankings compared by the cross-validation: the paper's counts, two mixtures, the parser alone, the product.
VARIANTS = {"paper": {"combine": "mix", "parser_weight": 0.0, "generalise": False},
            "mix-0.5": {"combine": "mix", "parser_weight": 0.5, "generalise": False},
            "mix-0.9": {"combine": "mix", "parser_weight": 0.9, "generalise": False},
            "parser": {"combine": "mix", "parser_weight": 1.0, "generalise": False},
            "product": {"combine": "product", "generalise": False},
            "paper-generalised": {"combine": "mix", "parser_weight": 0.0, "generalise": True},
            "product-generalised": {"combine": "product", "generalise": True}}


def questions_needed(ranker: TaskRanker, at_p: set[str], dist: dict[str, float], initial: str | None,
                     gold: str) -> int | None:
    """Questions until ``gold`` under the protocol (verification, then T'); None when never suggested."""
    if initial == gold:
        return 1
    order = [r.frame for r in ranker.rank(at_p, exclude=[initial] if initial else [], parser=dist)]
    if gold not in order:
        return None
    return (1 if initial else 0) + order.index(gold) + 1


def validate(commands: Sequence, folds: int = 2, seed: int = 0, variants: dict[str, dict] | None = None,
             progress: Callable[[], None] = lambda: None) -> dict:
    """Cross-validated on the corpus: how each ranking does on the parser's own mistakes.

    Each fold's parser (untuned CRFs, for time) and AT_D come from the other
    folds; every gold frame whose span the held-out parse labels with
    another frame (or misses) is one trial of the dialogue strategy.  This
    chooses the ranking on data that is not the evaluation's.
    """
    from ..nlu.gold import gold_frames
    from ..nlu.parser import Parser
    from ..nlu.pipeline import docs_from_words
    from ..nlu.tagging import folds as make_folds
    from .strategy import parser_distribution

    commands = list(commands)
    variants = variants or VARIANTS
    totals = {name: [0, 0] for name in variants}  # questions, resolved
    trials = 0
    confidences: list[tuple[float, bool]] = []  # every matched prediction: confidence, right frame
    for test in make_folds(len(commands), folds, seed):
        held = set(test)
        train = [c for i, c in enumerate(commands) if i not in held]
        parser = Parser.train(train, tune=False, seed=seed)
        rankers = {name: TaskRanker.from_commands(train, **kw) for name, kw in variants.items()}
        known = {f for f, _ in next(iter(rankers.values())).instances}
        for i in test:
            doc = docs_from_words([commands[i].words])[0]
            predicted = parser.frames(doc)
            at_p = {role for _, _, role, _ in parser.element_spans(doc)}
            for g in gold_frames(commands[i]):
                p = next((x for x in predicted if x.start < g.end and g.start < x.end), None)
                if p is not None:
                    confidences.append((p.confidence, p.name == g.name))
                if g.name not in known or (p is not None and p.name == g.name):
                    continue
                trials += 1
                dist = parser_distribution(p.name, p.confidence, p.alternatives) if p else {}
                for w, ranker in rankers.items():
                    n = questions_needed(ranker, at_p, dist, p.name if p else None, g.name)
                    if n is not None:
                        totals[w][0] += n
                        totals[w][1] += 1
        progress()
    return {"folds": folds, "seed": seed, "trials": trials,
            "rankings": {name: {"questions": q, "resolved": r, "mean": round(q / r, 3) if r else None}
                         for name, (q, r) in totals.items()},
            "thresholds": threshold_table(confidences)}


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

    sets = load_sets()
    parser = Parser.load(progress=not args.json)
    ranker = default_ranker()
    wordnet, note = _wordnet()
    results: dict = {}
    with tqdm(total=sum(map(len, sets.values())), desc="dialogues", unit="instruction",
              leave=False, disable=args.json or not sys.stderr.isatty()) as bar:
        for name, items in sets.items():
            results[name] = evaluate(parser, items, ranker, wordnet, progress=bar.update)
    results["protocol"] = {
        "verification": "every initial prediction verified (one mandatory question)",
        "counted": "verification and each suggestion one question; clarifications none",
        "participant": "simulated; yes only to the intended task type",
        "tcar_ranking": f"argument types AT_P against AT_D, relation {ranker.relation}, backoff {ranker.backoff}, "
                        f"parser weight {ranker.parser_weight}; ties by the parser's frame distribution",
        "wordnet": None if wordnet is None else f"{wordnet.measure} similarity, best over senses, "
                                                "to each task's 3 commonest training verbs",
        "parser": parser.info,
    }
    if note:
        results["note"] = note
    if args.validate:
        if args.validate < 2:
            raise InputError(f"--validate needs at least 2 folds (got {args.validate})")
        from ..corpus import load_corpus

        results["validation"] = validate(load_corpus(), folds=args.validate)
    if args.plot:
        plot(results, Path(args.plot))
    if args.json:
        print(json.dumps(results, indent=2, ensure_ascii=False))
    else:
        print(report(results))
    return 0


def report(results: dict) -> str:
    lines = []
    for name in SETS:
        r = results[name]
        wn = r["wordnet_questions"]
        lines.append(f"{name}: tcar {r['tcar_questions']} questions, {r['resolved']}/{r['instructions']} resolved"
                     + (f"; WordNet {wn} questions, {r['wordnet_resolved']}/{r['instructions']} resolved"
                        if wn is not None else ""))
        for row in r["per_instruction"]:
            wq = row.get("wordnet_questions")
            lines.append(f"  {row['instruction']!r:45} -> {row['intended']:24} initial {row['initial_prediction']}"
                         f"  tcar {row['tcar_questions']}{'' if row['tcar_resolved'] else ' (unresolved)'}"
                         + (f"  wordnet {wq}{'' if row['wordnet_resolved'] else ' (unresolved)'}"
                            if wq is not None else ""))
    if results.get("note"):
        lines.append(results["note"])
    return "\n".join(lines)


def plot(results: dict, path: Path) -> None:
    """Two panels as in the paper: questions per instruction, tcar beside WordNet."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(13, 5), gridspec_kw={"width_ratios": [10, 6]})
    for ax, name in zip(axes, SETS):
        rows = results[name]["per_instruction"]
        xs = range(len(rows))
        tcar = [r["tcar_questions"] for r in rows]
        ax.bar([x - 0.2 for x in xs], tcar, width=0.4, label=f"tcar-asp ({sum(tcar)})")
        if all(r.get("wordnet_questions") is not None for r in rows):
            wn = [r["wordnet_questions"] for r in rows]
            ax.bar([x + 0.2 for x in xs], wn, width=0.4, label=f"WordNet baseline ({sum(wn)})")
        ax.set_xticks(list(xs))
        ax.set_xticklabels([r["instruction"] for r in rows], rotation=60, ha="right", fontsize=8)
        ax.set_ylabel("questions until the intended task")
        ax.set_title(f"{name} instructions")
        ax.legend()
    fig.tight_layout()
    try:
        fig.savefig(path, format="png", dpi=120)
    except OSError as err:
        raise InputError(f"{path}: cannot write the plot: {err.strerror or err}") from None
    finally:
        plt.close(fig)
