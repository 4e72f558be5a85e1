"""The clingo driver: one logic program grounds the instruction, applies Algorithm 1 and plans.

Why multi-shot: the base part decides, from the tasks' facts and the world's,
the frame reading, the individuals, the status and the initial and goal states;
then the same Control plans task by task (clingo's incmode scheme: ``step(t)``,
``check(t)`` with an ``#external query(t)``), each task's plan the shortest one
from the state the earlier plans led to, earlier steps kept as assumptions.
Serialized planning stays cheap where one horizon for all tasks explodes, and
the rules ground only the individuals the tasks touch (world.lp's relevance).
All knowledge is in ``rules/*.lp``; this module only moves symbols around.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import clingo
from clingo import ast

from ..errors import ConfigError, TcarError
from ..kb.view import paused_gc
from ..kb.world import World
from ..outcome import Hints, Outcome, Question
from ..tasks import Argument, ParsedInstruction, Task
from . import plans
from .facts import add_facts, fact, instruction_facts, recut_arguments
from .program import Knowledge, block, knowledge, later_part, program, rule_files, statements_for
from .messages import Speaker, text_of


@dataclass
class SolveOptions:
    """Switches of the paper's evaluation and planning bounds.

    ``use_world_context`` False is the paper's static templates (baseline and
    Id-P0): assumed atoms taken as they are, nothing inferred from the world.
    ``resolve_pronouns`` False leaves "it"/"there" unresolved (no coreference).
    """

    horizon: int = 40  # steps for the whole instruction
    task_horizon: int = 25  # steps for one task
    use_world_context: bool = True
    resolve_pronouns: bool = True
    rules_dirs: list[Path] = field(default_factory=list)


class BaseModel:
    """What the base part decided, as shown symbols (grouped by signature once)."""

    def __init__(self, symbols: list[clingo.Symbol]):
        self.symbols = symbols
        self._groups = signatures(symbols)

    def atoms(self, name: str, arity: int) -> list[clingo.Symbol]:
        return self._groups.get((name, arity), [])

    def status(self) -> str:
        found = self.atoms("status", 1)
        if len(found) != 1:
            raise TcarError(f"internal error: the rules gave {len(found)} statuses")
        return found[0].arguments[0].name


def signatures(symbols: list[clingo.Symbol]) -> dict[tuple[str, int], list[clingo.Symbol]]:
    """Symbols by (name, arity): one pass instead of one ``match`` per symbol and signature."""
    out: dict[tuple[str, int], list[clingo.Symbol]] = {}
    for sym in symbols:
        out.setdefault((sym.name, len(sym.arguments)), []).append(sym)
    return out


class Run:
    """One solve of one instruction: the Control, the base decision, the plan."""

    def __init__(self, parsed: ParsedInstruction, world: World, hints: Hints | None, options: SolveOptions,
                 around: Sequence[str] = ()):
        self.parsed, self.world, self.hints, self.options = parsed, world, hints or Hints(), options
        errors: list[str] = []  # the logger keeps no reference to the Run: no cycle to collect
        self.errors = errors
        self.ctl = clingo.Control(["--warn=none"], logger=lambda _code, msg: errors.append(msg))
        try:
            self.prog = prog = program(rule_files(options.rules_dirs))
            self.world_facts: Knowledge = knowledge(world, prog)
            self.facts = facts = instruction_facts(parsed, hints, options.use_world_context,
                                                   options.resolve_pronouns)
            # individuals whose facts the rules asked for (``expand/1``), as facts naming them: relevance seeds
            facts.extend(("expanded", iri) for iri in around)
            statements, used = statements_for(prog, self.world_facts, facts)
            with ast.ProgramBuilder(self.ctl) as builder:
                for statement in statements:
                    builder.add(statement)
            used.load(self.ctl)
            add_facts(self.ctl, facts)
            self.ctl.ground([("base", []), ("check", block(0, 0))])
            self.ctl.assign_external(_OBEYING, None)  # free: every solve assumes it (settled_at)
            #: the driver's switches grounded so far, each with its number (a task or a step)
            self.switch_atoms: dict[str, list[tuple[clingo.Symbol, int]]] = {name: [] for name in _SWITCHES}
            self._free_switches()
        except RuntimeError as err:
            detail = self.errors[0].strip().splitlines()[0] if self.errors else str(err)
            raise ConfigError(f"the rules do not load: {detail}") from None
        self.speaker = Speaker(world)
        #: (task, first step - 1, last step) of each planned task; the plan so far as assumptions.
        self.segments: list[tuple[int, int, int]] = []
        self.fixed: list[tuple[clingo.Symbol, bool]] = []
        self.grounded = 0
        self.horizon = 0  # active(1..horizon) are true
        self.current: int | None = None  # the task being planned
        #: whether plans keep off what a task the person said not to do brings about (planner.lp obeying)
        self.obeying = True
        self.untouched: list[plans.Fluent] = []
        #: whether the rules answered a question with an answer of their own, not the fallback ``no_answer``
        self.answered = False

    def _free_switches(self) -> None:
        """Make the driver's switches just grounded free atoms: every solve assumes each of them (:meth:`settled`)."""
        for name, have in self.switch_atoms.items():
            seen = {sym for sym, _n in have}
            for atom in self.ctl.symbolic_atoms.by_signature(name, 1):
                if atom.is_external and atom.symbol not in seen:
                    self.ctl.assign_external(atom.literal, None)
                    have.append((atom.symbol, atom.symbol.arguments[0].number))

    def solve(self, assumptions: Sequence[tuple[clingo.Symbol, bool]] = ()) -> list[clingo.Symbol] | None:
        if not assumptions:
            assumptions = self.settled
        found: list[list[clingo.Symbol]] = []
        self.ctl.solve(assumptions=list(assumptions), on_model=lambda m: found.append(m.symbols(shown=True)))
        return found[-1] if found else None

    def ground_later(self, part: str) -> None:
        """Add and ground a part no solve grounds (the PDDL export's ``pddl``), with the world's facts it mentions."""
        statements, world_facts = later_part(self.prog, self.world_facts, self.facts, part)
        with ast.ProgramBuilder(self.ctl) as builder:
            for statement in statements:
                builder.add(statement)
        add_facts(self.ctl, world_facts)
        self.ctl.ground([(part, [])])

    # ---- planning ----
    #: Steps grounded per call: a ground call has a fixed cost larger than one step's rules.
    CHUNK = 6

    def plan(self, tasks: list[int]) -> tuple[dict[tuple[str, int], list[clingo.Symbol]], int] | tuple[None, int]:
        """Plan the action tasks in order; returns the last model (by signature) and its horizon (or the failed task).

        By signature because each task's plan is read from it already: grouping a model costs a
        foreign call per symbol, so the last one is not grouped twice.
        """
        t, fixed, model, groups = 0, self.fixed, None, None
        for k in tasks:
            self.current = k
            start = t
            while True:
                self._ground_to(t)
                self.horizon = t
                model = self.solve(self.settled_at(t))
                if model is not None:
                    break
                if t - start >= self.options.task_horizon or t >= self.options.horizon:
                    return None, k
                t += 1
            groups = signatures(model)
            acts = plans.occurrences(groups.get(("occurs", 2), []))
            fixed += [(fact("occurs", acts[s], s), True) for s in range(start + 1, t + 1)]
            self.segments.append((k, start, t))
        return groups, t

    @property
    def settled(self) -> list[tuple[clingo.Symbol, bool]]:
        """The plan so far, the task being planned (``current/1``) and the live steps (``active/1``), as assumptions.

        Assumptions, not assigned externals: assigning an external after a solve costs clingo
        a program update (about 0.1 ms, a few per solve).  The switches are free atoms
        (:meth:`_free_switches`), so every solve assumes each of them, true or false.
        """
        return self.settled_at(None)

    def settled_at(self, query: int | None) -> list[tuple[clingo.Symbol, bool]]:
        """:meth:`settled`, with the goal test of step ``query`` on."""
        on = {"current": self.current, "query": query}
        out = list(self.fixed) + [(_OBEYING, self.obeying)]
        out += [(sym, n <= self.horizon) for sym, n in self.switch_atoms["active"]]
        for name in ("current", "query"):
            out += [(sym, n == on[name]) for sym, n in self.switch_atoms[name]]
        return out

    def _ground_to(self, horizon: int) -> None:
        """Ground the steps up to ``horizon`` if needed (steps after the horizon do nothing)."""
        while self.grounded < horizon:
            first = self.grounded + 1
            last = min(first + self.CHUNK - 1, self.options.horizon)
            self.ctl.ground([("step", block(first, last)), ("check", block(first, last))])
            self.grounded = last
            self._free_switches()


#: the externals the driver switches (rules/planner.lp, rules/domain.lp): the task being planned,
#: the steps that may act, the step whose goal test is on
_SWITCHES = ("current", "active", "query")
#: ... and whether what the person said not to do is kept off (planner.lp)
_OBEYING = clingo.Function("obeying")


def _ordered(items: list[clingo.Symbol]) -> list[clingo.Symbol]:
    return sorted(items, key=lambda s: (s.arguments[0].number, str(s)))


class Report:
    """Builds the Outcome from the base model (and the plan), rendering every message."""

    def __init__(self, run: Run, base: BaseModel):
        self.run, self.base = run, base
        self.speaker = run.speaker
        self.speaker.name_classes = {text_of(s.arguments[0]): s.arguments[1].name
                                     for s in base.atoms("name_class", 2)}

    def tasks(self) -> list[Task]:
        chosen = {s.arguments[0].number: s.arguments[1].string for s in self.base.atoms("chosen", 2)}
        out = []
        for k, task in enumerate(self.run.parsed.tasks):
            ents = {role: text_of(v) for role, v in self._by_role("entity", k).items()}
            cuts = {role: v.number for role, v in self._by_role("cut_at", k).items()}
            moved = {role: v.number for role, v in self._by_role("moved", k).items()}
            starts = {role: v.number for role, v in self._by_role("starts_at", k).items()}
            args = recut_arguments(task, self.run.parsed, cuts, moved, starts) if cuts or starts else list(task.arguments)
            renamed = {role: v.string for role, v in self._by_role("reroled", k).items()}
            if renamed:  # the role a phrase's first words made it (world.lp led/4)
                args = [dataclasses.replace(a, role=renamed[a.role]) if a.role in renamed else a for a in args]
                ents = {renamed.get(role, role): e for role, e in ents.items()}
            found = self._found(k, {a.role for a in args})
            # (the parser's words the rules read under another role, none under its own: "give the mug to bob and
            # the book to alice", the list's Goal "to bob" the Giving's Recipient, had listed both)
            args = [a for a in args if a.role in ents or not any(f.start == a.start and f.end == a.end for f in found)]
            args += found
            for (hk, role), words in self.run.hints.arguments.items():
                if hk == k:
                    args = [a for a in args if a.role != role] + [Argument(role, words, source="dialogue")]
            out.append(dataclasses.replace(task, frame=chosen.get(k, task.frame), arguments=args, entities=ents))
        return out

    def _by_role(self, name: str, k: int) -> dict[str, clingo.Symbol]:
        """Role -> value of the rules' ``name(K, Role, Value)`` atoms of task ``k`` (entity/3, cut_at/3, ...)."""
        return {s.arguments[1].string: s.arguments[2] for s in self.base.atoms(name, 3) if s.arguments[0].number == k}

    def _found(self, k: int, given: set[str]) -> list[Argument]:
        """The arguments the rules found in words the parser left out ("bring the milk [to alice]"), so that
        the task shows every argument its entities come from."""
        tokens, out = self.run.parsed.tokens, []
        for s in sorted(self.base.atoms("found_arg", 4), key=str):
            task, role, a, b = (s.arguments[0].number, s.arguments[1].string, s.arguments[2].number,
                                s.arguments[3].number)
            if task == k and role not in given:
                out.append(Argument(role, " ".join(tokens[a:b]), a, b, tokens[b - 1].lower()))
        return out

    def declined(self) -> list[tuple[int, str, tuple[clingo.Symbol, ...]]]:
        """The notes of what the robot will not do, in the person's words from the verb on (rules:
        ``declined/1``, "do not open the fridge": "As you asked, I will not do that ("open the fridge")."; and
        ``withheld/1``, a condition not met: "So I will not do that (...)."), quoted: "bring me the umbrella" is
        the person's "me"."""
        tokens, out = self.run.parsed.tokens, []
        for name in ("declined", "withheld"):
            for s in _ordered(self.base.atoms(name, 1)):
                k = s.arguments[0].number
                task = self.run.parsed.tasks[k]
                end = max([task.lu_end] + [a.end for a in task.arguments if a.start >= task.lu_start])
                words = " ".join(tokens[task.lu_start:end]) if task.lu_start >= 0 else task.lexical_unit
                out.append((k, name, (clingo.String(words), *self._copy_of(k))))
        return out

    def _copy_of(self, k: int) -> tuple[clingo.Symbol, ...]:
        """``e(individual)`` of a task copied with others for one individual (solver.one_task_each), the one its
        copy is settled on; () for any other task. "if the door is open, close it", two doors: what is not done
        is said of one door, while the plan closes the other."""
        if k not in self.run.hints.copy_groups:
            return ()
        iris = [iri for (task, _), iri in sorted(self.run.hints.referents.items()) if task == k]
        return (clingo.Function("e", [clingo.String(iris[0])]),) if iris else ()

    def messages(self, name: str, section: str, more: Sequence[tuple[int, str, Sequence[clingo.Symbol]]] = (),
                 across: bool = False, tasks: range | None = None) -> list[str]:
        """The rules' messages ``name/3`` (and ``more`` after them) as sentences, each said once (with
        ``across``, joined over the tasks: Speaker.sentences); with ``tasks``, only those of the tasks in it."""
        said = [(s.arguments[0].number, s.arguments[1].name, s.arguments[2].arguments)
                for s in _ordered(self.base.atoms(name, 3))] + list(more)
        return self.speaker.sentences(section, [m for m in said if tasks is None or m[0] in tasks], across)

    def _verb(self, task: Task) -> str:
        """The task's words as a question repeats them, in their base form ("is the door closed?" asks
        "What should I close?", not "What should I closed?")."""
        lemmas = self.run.parsed.lemmas
        if 0 <= task.lu_start < task.lu_end <= len(lemmas):
            return " ".join(lemmas[task.lu_start:task.lu_end])
        return task.lexical_unit

    def _which_head(self, task: Task, role: str) -> str:
        """The word a which-question asks about: the rules' (report.lp which_word/3, a pronoun's antecedent),
        else the argument's head or words, else the role."""
        said = self.base.atoms("which_word", 3)
        if said:
            return said[0].arguments[2].string
        arg = task.argument(role)
        return (arg.head or arg.text) if arg else role

    def question(self, tasks: list[Task]) -> Question | None:
        found = self.base.atoms("question", 3)
        if not found:
            return None
        k, kind, role = found[0].arguments[0].number, found[0].arguments[1].name, found[0].arguments[2].string
        task = tasks[k]
        fields = {a.role: self.speaker.voiced(a.text, a.head, task.entities.get(a.role)) for a in task.arguments}
        fields["lexical_unit"] = self._verb(task)
        if kind == "which":
            cands = sorted(text_of(s.arguments[2]) for s in self.base.atoms("question_candidate", 3))
            head = self._which_head(task, role)
            return Question("which", self.speaker.which(head, cands, fields), k, role, task.frame, cands, head,
                            dict(self.speaker.name_classes))
        return Question("missing", self.speaker.missing(task.frame, role, fields), k, role, task.frame)


def solve(parsed: ParsedInstruction, world: World, hints: Hints | None = None,
          options: SolveOptions | None = None) -> Outcome:
    """Ground, check and plan one instruction in ``world``; the status says what came of it."""
    return solve_run(parsed, world, hints, options)[0]


def solve_run(parsed: ParsedInstruction, world: World, hints: Hints | None = None,
              options: SolveOptions | None = None) -> tuple[Outcome, "Run"]:
    """:func:`solve`, also handing back the Control (the PDDL export reads more from it).

    Python's cyclic collector is paused meanwhile: a solve makes thousands of short-lived
    objects, and each collection they trigger walks every object alive (the world graphs,
    the parser's models): about 2 ms of a 30 ms solve; a solve makes no cyclic garbage.
    """
    with paused_gc():
        return _solve_run(parsed, world, hints, options or SolveOptions())


def _solve_run(parsed: ParsedInstruction, world: World, hints: Hints | None,
               options: SolveOptions) -> tuple[Outcome, "Run"]:
    run, base = _grounded(parsed, world, hints, options)
    report = Report(run, base)
    # what the counting said ("There are three mugs; I chose ...", "There are three mugs."): the copies' pass
    # counts nothing
    counting = Counting(report)
    each = _each_of(base)
    if each:
        together = frozenset(s.arguments[0].number for s in base.atoms("each_with", 2))
        parsed, hints = one_task_each(parsed, hints or Hints(), each, together)
        run, base = _grounded(parsed, world, hints, options)
        report = Report(run, base)
    tasks = report.tasks()
    # (a question said after a task to act for is answered once the plan reaches it, not before: _staged)
    later = [s.arguments[0].number for s in base.atoms("asked_later", 1)]
    told = _told(report, counting, bool(each),
                 range(_undone(hints), len(tasks) if base.status() == "planned" else min(later, default=len(tasks))))
    out = Outcome(parsed.text, base.status(), tasks=tasks, notes=told.notes)
    out.answer = told.answer
    run.answered = out.answer is not None
    if out.status == "answered" and out.answer is None:  # a question the rules found no answer to ("who is there")
        out.answer = run.speaker.render("answers", "no_answer", [])
    if out.status in ("infeasible", "not_understood"):
        out.explanation = " ".join(report.messages("explain", "explanations")) or None
        return out, run
    if out.status == "needs_input":
        out.question = report.question(tasks)
        return out, run
    run.untouched = untouched(run.world_facts, base)
    out.final_state = plans.state_at(base.atoms("state", 2), 0, run.untouched)
    if out.status == "planned":
        groups = _plan(run, report, out)
        if groups is not None:
            out = _staged(run, report, out, groups, counting, bool(each))
    return out, run


@dataclass
class Counting:
    """What the counting said, before the copies' pass (which counts nothing): its notes and answers by task."""

    report: "Report"

    def notes(self, tasks: range) -> list[str]:
        return self.report.messages("count_note", "notes", tasks=tasks)

    def answers(self, tasks: range) -> list[str]:
        return self.report.messages("count_answer", "answers", tasks=tasks)


def _undone(hints: Hints | None) -> int:
    """The first task an earlier stage did not do (``Hints.done_before``): the tasks from it on are this solve's to tell."""
    return max(hints.done_before) + 1 if hints and hints.done_before else 0


@dataclass
class Told:
    notes: list[str]
    answers: list[str]

    @property
    def answer(self) -> str | None:
        return " ".join(self.answers) or None


def _told(report: "Report", counting: Counting, copied: bool, tasks: range) -> Told:
    """The notes and the answer of the tasks in ``tasks``: the counting's first."""
    notes = counting.notes(tasks) + report.messages("note", "notes", report.declined(), across=True, tasks=tasks)
    # (the copies of one question, "which rooms are there", answer as one: "The bathroom, ... are rooms.")
    answers = counting.answers(tasks) + report.messages("answer", "answers", across=copied, tasks=tasks)
    return Told(notes, answers)


def _staged(run: Run, report: "Report", out: Outcome, groups: dict, counting: Counting, copied: bool) -> Outcome:
    """The outcome with each question said after a task the robot acts for asked of the world as the plan leaves it
    there (report.lp ``asked_later/1``: "take the mug and tell me where it is", "open the fridge and if it is open take
    the coke"): the instruction is solved again from the state the plan reaches before the question, the tasks
    before it done (``Hints.done_before``, their frames and individuals as this solve chose them), and the plan,
    notes and answers from the question on are that solve's.  Unchanged where no step comes before the question.

    A solve per stage, not one program: the base part answers before any step is planned, and what the answer is
    decides what is done after it (a condition), so the state the question sees must be known before its solve.
    """
    occurs = plans.occurrences(groups.get(("occurs", 2), []))
    reached = None
    for s in sorted(report.base.atoms("asked_later", 1), key=lambda s: s.arguments[0].number):
        k = s.arguments[0].number
        t = max((last for j, _first, last in run.segments if j < k), default=0)
        if t > 0:
            reached = k, t
            break
    if reached is None:
        return out
    k, t = reached
    world = run.world.copy()
    world.apply_state(plans.state_at(groups.get(("state", 2), []), t, run.untouched))
    hints = run.hints
    done = frozenset(range(k))
    fixed = dataclasses.replace(
        hints, done_before=hints.done_before | done,
        frames={**{j: out.tasks[j].frame for j in done}, **hints.frames},
        referents={**{(j, role): e for j in done for role, e in out.tasks[j].entities.items()}, **hints.referents})
    later, _ = _solve_run(run.parsed, world, fixed, run.options)
    if later.status not in ("planned", "answered"):
        return later
    told = _told(report, counting, copied, range(_undone(hints), k))
    # (a sentence both say is said once, as within one solve: "check if the tv is on", the check and its clause)
    answers = told.answers + [a for a in (later.answer,) if a and a not in told.answers]
    return dataclasses.replace(
        later, status="planned", tasks=out.tasks[:k] + later.tasks[k:],
        notes=told.notes + [n for n in later.notes if n not in told.notes],
        answer=" ".join(answers) or None, plan=plans.steps(occurs, 1, t) + later.plan)


def _grounded(parsed: ParsedInstruction, world: World, hints: Hints | None,
              options: SolveOptions) -> tuple[Run, BaseModel]:
    """The Control and its base decision, built once more around the individuals the rules asked for."""
    run = Run(parsed, world, hints, options)
    base = _base(run)
    around = _around(run, base)
    if around:
        run = Run(parsed, world, hints, options, around)
        base = _base(run)
    return run, base


def _each_of(base: BaseModel) -> dict[int, tuple[str, list[str]]]:
    """Task -> (role, individuals): the slots whose words mean every individual they fit (report.lp
    ``each_of/3``, "close all the doors"), one role per task."""
    out: dict[int, tuple[str, list[str]]] = {}
    for s in sorted(base.atoms("each_of", 3), key=str):
        k, role = s.arguments[0].number, s.arguments[1].string
        if out.setdefault(k, (role, []))[0] == role:
            out[k][1].append(text_of(s.arguments[2]))
    return out


def one_task_each(parsed: ParsedInstruction, hints: Hints, each: dict[int, tuple[str, list[str]]],
                  together: frozenset[int] = frozenset()) -> tuple[ParsedInstruction, Hints]:
    """The instruction with each task of ``each`` copied once per individual, each copy's role settled on
    its own individual as a which-answer settles it; the hints follow their tasks to the new indices.
    A task of ``together`` (a pronoun taking the task before it up: "take all the mugs and put them
    in the sink") goes with that task, individual by individual: take one, put it, take the next.

    Copies, not one task with several values: every template, the planner and the report
    read one value per slot, and a robot closing all the doors closes one after another,
    as it brings each member of a list ("the mug and the book", nlu/coordination.py).
    """
    tasks: list[Task] = []
    copies: dict[int, list[int]] = {}
    groups: dict[int, int] = {}
    k = 0
    while k < len(parsed.tasks):
        run = [k]
        while run[-1] + 1 in together and k in each and each.get(run[-1] + 1, ("", []))[1] == each[k][1]:
            run.append(run[-1] + 1)
        for _ in range(len(each[k][1]) if k in each else 1):
            group = len(tasks)
            for j in run:
                copies.setdefault(j, []).append(len(tasks))
                if len(run) > 1:
                    groups[len(tasks)] = group
                tasks.append(dataclasses.replace(parsed.tasks[j]))
        k = run[-1] + 1
    out = dataclasses.replace(
        hints, arguments={(c, role): v for (k, role), v in hints.arguments.items() for c in copies.get(k, ())},
        referents={(c, role): v for (k, role), v in hints.referents.items() for c in copies.get(k, ())},
        frames={c: v for k, v in hints.frames.items() for c in copies.get(k, ())}, copy_groups=groups)
    for k, (role, individuals) in each.items():
        for c, individual in zip(copies[k], individuals):
            out.referents[(c, role)] = individual
    return dataclasses.replace(parsed, tasks=tasks), out


def _base(run: Run) -> BaseModel:
    base_syms = run.solve()
    if base_syms is None:
        raise TcarError("internal error: the rules have no answer set for this instruction")
    return BaseModel(base_syms)


def _around(run: Run, base: BaseModel) -> list[str]:
    """The individuals around those the rules asked to expand (report.lp ``expand/1``), for a second pass.

    Relevance (relevance.py) lets in only what the instruction's words can concern and what
    locates it; "what is on the kitchen table?" concerns what the table holds, which nothing
    in the instruction names.  The rules say so, and the Control is built once more with them.
    """
    index = run.world_facts.index
    said = [s.arguments[0] for s in base.atoms("expand", 1)]
    asked = [s.string for s in said if s.type == clingo.SymbolType.String]
    # a class (a constant: "all the devices"), every individual of it
    kinds = [s.name for s in said if s.type == clingo.SymbolType.Function and not s.arguments]
    return sorted(({m for iri in asked for m in index.around(iri)} - set(asked))
                  | {m for kind in kinds for m in index.holding(kind)})


def untouched(world: Knowledge, base: BaseModel) -> list[plans.Fluent]:
    """The world's initial fluents the program did not carry (they stay as they are)."""
    carried = {s.arguments[0] for s in base.atoms("carried", 1)}
    return [fl for sym, fl in world.fluents.items() if sym not in carried]


def _no_plan(run: Run, out: Outcome, failed: int) -> str:
    """Why planning stopped: the task needs more steps than one task may take, or the tasks before it
    used up the steps of the whole request (ten errands may each be easy and still not fit)."""
    frame = clingo.String(run.speaker.frame_name(out.tasks[failed].frame))
    horizon, task_horizon = run.options.horizon, run.options.task_horizon
    start = run.segments[-1][2] if run.segments else 0  # the steps the tasks before it take
    if start == 0 or start + task_horizon <= horizon:
        return run.speaker.render("explanations", "no_plan", [clingo.String(str(min(task_horizon, horizon))), frame])
    place = (clingo.String(str(n)) for n in (failed + 1, len(out.tasks), start))
    return run.speaker.render("explanations", "no_plan_instruction", [clingo.String(str(horizon)), frame, *place])


def _forbidding(run: Run, report: Report, order: list[int], out: Outcome, failed: int) -> str | None:
    """Why planning stopped, if what the person said not to do is why: planned again without keeping off
    it, the tasks have a plan ("don't open the fridge, just bring me the milk", the milk in the fridge)."""
    said_not = sorted(s.arguments[0].number for s in report.base.atoms("said_not", 1))
    if not said_not:
        return None
    run.fixed, run.segments, run.obeying = [], [], False
    try:
        groups, _ = run.plan(order)
    finally:
        run.obeying = True
    if groups is None:
        return None
    words = {k: w for k, _key, (w,) in report.declined()}
    frame = clingo.String(run.speaker.frame_name(out.tasks[failed].frame))
    return run.speaker.render("explanations", "forbidden", [frame, clingo.String("; ".join(
        words[k].string for k in said_not if k in words))])


def _plan(run: Run, report: Report, out: Outcome) -> dict | None:
    """Plan the tasks into ``out``; the last model by signature, None where nothing was planned."""
    order = sorted(s.arguments[0].number for s in report.base.atoms("plan_task", 1))
    if not order:  # every task is one the person said not to do: nothing to plan
        return None
    groups, last = run.plan(order)
    if groups is None:
        out.status, out.final_state, out.notes = "infeasible", [], out.notes
        out.explanation = _forbidding(run, report, order, out, last) or _no_plan(run, out, last)
        return None
    out.plan = plans.steps(plans.occurrences(groups.get(("occurs", 2), [])), 1, last)
    out.final_state = plans.state_at(groups.get(("state", 2), []), last, run.untouched)
    return groups
