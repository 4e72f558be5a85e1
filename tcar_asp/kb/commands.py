"""``tcar-asp kb ...``: query, update, show and observe a world; convert HuRIC maps; load a store.

Without ``--world`` (or ``--store``) the bundled default world is read; it is
never written, so a command that would change it stops with exit status 2.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..errors import InputError
from .world import World, load_world

_WORLD_HELP = "world file (Turtle); default: the bundled house"
_STORE_HELP = "a world in a store: oxigraph:DIR or sparql:URL"


def register(subparsers: argparse._SubParsersAction) -> None:
    kb = subparsers.add_parser("kb", help="the RDF world model: query, update, show, observe")
    sub = kb.add_subparsers(dest="kb_command", metavar="ACTION", parser_class=type(kb))

    query = _with_world(sub.add_parser("query", help="run a read-only SPARQL 1.1 query"))
    query.add_argument("sparql", help="the query text, @FILE.rq, or - for standard input")
    query.add_argument("--json", action="store_true", help="print W3C SPARQL 1.1 Query Results JSON")
    query.set_defaults(func=cmd_query)

    update = _with_world(sub.add_parser("update", help="run a SPARQL 1.1 Update (new facts win over old)"))
    update.add_argument("sparql", help="the update text, @FILE.ru, or - for standard input")
    update.set_defaults(func=cmd_update)

    show = _with_world(sub.add_parser("show", help="a readable summary: rooms, what is where, states"))
    show.set_defaults(func=cmd_show)

    observe = _with_world(sub.add_parser("observe", help="add perceived facts; they win over what the world said"))
    observe.add_argument("facts", type=Path, help="a Turtle file of observed facts")
    observe.set_defaults(func=cmd_observe)

    facts = _with_world(sub.add_parser("facts", help="print the ASP facts the fluent mappings give the planner"))
    facts.set_defaults(func=cmd_facts)

    huric = sub.add_parser("from-huric", help="write the world of a HuRIC command's semantic map")
    huric.add_argument("command_id", help="a command id of the bundled corpus")
    huric.add_argument("-o", "--output", type=Path, help="Turtle file to write (default: standard output)")
    huric.set_defaults(func=cmd_from_huric)

    load = sub.add_parser("load", help="replace the world in a store by a world file")
    load.add_argument("file", type=Path, help="the world file")
    load.add_argument("--store", required=True, help=_STORE_HELP)
    load.set_defaults(func=cmd_load)


def _with_world(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--world", type=Path, help=_WORLD_HELP)
    where.add_argument("--store", help=_STORE_HELP)
    return parser


def _open(args: argparse.Namespace, write: bool = False) -> World:
    if write and not args.world and not args.store:
        raise InputError(f"kb {args.kb_command}: the bundled default world is never modified; "
                         "give --world FILE (or --store)")
    return load_world(args.world, store=args.store)


def read_text_arg(value: str, what: str) -> str:
    """A SPARQL argument: the text itself, ``@FILE``, or ``-`` for standard input."""
    if value == "-":
        text = sys.stdin.read()
    elif value.startswith("@"):
        path = Path(value[1:])
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise InputError(f"{path}: no such file") from None
        except (OSError, UnicodeDecodeError) as err:
            raise InputError(f"{path}: cannot read: {err}") from None
    else:
        text = value
    if not text.strip():
        raise InputError(f"empty {what}")
    return text


def _kind(text: str, wanted: str) -> str:
    """'query' or 'update', before anything runs; text that is neither gets the complaint of the
    parser for what the command runs (``wanted``), not the other's: a broken INSERT told that a
    SELECT was expected points the user the wrong way."""
    from rdflib.plugins.sparql.parser import parseQuery, parseUpdate
    complaints = {}
    for kind, parse in (("query", parseQuery), ("update", parseUpdate)):
        try:
            parse(text)
            return kind
        except Exception as err:
            complaints[kind] = err
    raise _syntax_error(text, complaints[wanted], wanted)


def _syntax_error(text: str, err: Exception, kind: str) -> InputError:
    """One line: where the text stops parsing, and what follows there.

    The update grammar reads a whole operation or nothing, so its own message is
    only "Expected end of text" at the operation's start; the place and the words
    from it say more.
    """
    loc = getattr(err, "loc", None)
    if kind == "update" and isinstance(loc, int):
        rest = " ".join(text[loc:].split())
        shown = rest if len(rest) <= 60 else rest[:57] + "..."
        where = f"line {getattr(err, 'lineno', '?')}, column {getattr(err, 'col', '?')}"
        return InputError(f"bad SPARQL Update: the operation at {where} does not parse: {shown!r}")
    return InputError(f"bad SPARQL: {' '.join(str(err).split())}")


def cmd_query(args: argparse.Namespace) -> int:
    text = read_text_arg(args.sparql, "query")
    if _kind(text, "query") == "update":
        raise InputError("kb query runs read-only queries; this is a SPARQL Update: use 'tcar-asp kb update'")
    world = _open(args)
    try:
        result = world.query(text)
    except InputError:
        raise
    except Exception as err:
        raise InputError(f"bad SPARQL: {' '.join(str(err).split())}") from None
    _print_result(result, world, args.json)
    return 0


def _print_result(result, world: World, as_json: bool) -> None:
    out = sys.stdout
    if result.type in ("CONSTRUCT", "DESCRIBE"):
        for prefix, ns in world.graph.namespaces():
            result.graph.bind(prefix, ns, override=True)
        out.write(result.graph.serialize(format="json-ld" if as_json else "turtle"))
    elif as_json:
        out.write(result.serialize(format="json").decode("utf-8") + "\n")
    elif result.type == "ASK":
        print("true" if result.askAnswer else "false")
    else:
        names = [str(v) for v in result.vars]
        print("\t".join("?" + n for n in names))
        nm = world.graph.namespace_manager
        for row in result:
            print("\t".join("" if v is None else v.n3(nm) for v in row))


def cmd_update(args: argparse.Namespace) -> int:
    text = read_text_arg(args.sparql, "update")
    if _kind(text, "update") == "query":
        raise InputError("kb update runs SPARQL Updates; this is a query: use 'tcar-asp kb query'")
    world = _open(args, write=True)
    change = world.update(text)
    world.save()
    print(change.summary())
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    from .summary import summary
    print(summary(_open(args)))
    return 0


def cmd_observe(args: argparse.Namespace) -> int:
    from .world import read_graph
    world = _open(args, write=True)
    facts, _ = read_graph(args.facts)
    change = world.observe(facts)
    world.save()
    print(change.summary())
    return 0


def cmd_facts(args: argparse.Namespace) -> int:
    for fact in _open(args).facts():
        print(f"{fact}.")
    return 0


def cmd_from_huric(args: argparse.Namespace) -> int:
    from .semantic_map import find_command, world_from_command
    world = world_from_command(find_command(args.command_id))
    if args.output:
        world.save(args.output)
    else:
        from .world import turtle_bytes
        sys.stdout.write(turtle_bytes(world.graph, world.prefixes).decode("utf-8"))
    return 0


def cmd_load(args: argparse.Namespace) -> int:
    from .stores import import_world
    world = import_world(load_world(args.file), args.store)
    print(f"{args.store}: {len(world.local_graph())} triples from {args.file}")
    world.close()
    return 0
