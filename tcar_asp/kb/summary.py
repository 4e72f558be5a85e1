"""``kb show``: a world as a person reads it, built from the planner's own facts so it shows what the planner sees."""

from __future__ import annotations

from collections import defaultdict

from .declared import local_name
from .fluents import world_rows
from .world import World

_NAMES = "SELECT ?e ?l WHERE { ?e rdfs:label ?l }"


def _strings(rows) -> list[tuple[str, ...]]:
    return [tuple(str(v) for v in row) for row in rows if None not in row]


class _Names:
    """Individuals by their first label (or their IRI's local name)."""

    def __init__(self, world: World):
        self.names: dict[str, str] = {}
        for e, label in sorted(_strings(world.view().select(_NAMES)[1])):
            self.names.setdefault(e, label)

    def __call__(self, iri: str) -> str:
        return self.names.get(iri) or local_name(iri)

    def sorted(self, iris) -> list[str]:
        return sorted(iris, key=lambda i: self(i).lower())


def summary(world: World) -> str:
    """Rooms and their connections, what is where, who holds what, the states of things."""
    rows = {name: _strings(r) for name, (_, r) in world_rows(world).items()}
    name = _Names(world)
    classes = defaultdict(set)
    for e, c in rows.get("isa", []):
        classes[e].add(local_name(c).lower())  # the class's constant in isa/2
    rooms = name.sorted(e for e, cs in classes.items() if "room" in cs)
    room_of = dict(rows.get("in_room", []))
    on = defaultdict(list)
    for holder, obj in rows.get("hasobject", []):
        on[holder].append(obj)
    state = dict(rows.get("current_state", []))
    lines = [f"World {world.path or getattr(world.backend, 'spec', '(in memory)')}: "
             f"{len(rooms)} rooms, {sum(1 for cs in classes.values() if 'object' in cs)} objects"]
    lines.append("Rooms: " + (", ".join(map(name, rooms)) or "none"))
    pairs = sorted({tuple(sorted((name(a), name(b)))) for a, b in rows.get("connected", []) if a != b})
    lines.append("Connections: " + ("; ".join(f"{a} - {b}" for a, b in pairs) if pairs
                                     else "none declared (every room reaches every other)"))
    held = [o for (o,) in rows.get("holds", [])]
    robot_at = [p for (p,) in rows.get("at_robot", [])]
    lines.append("Robot: " + (f"at {name(robot_at[0])}" if robot_at else "place unknown")
                 + (f", holding {', '.join(map(name, held))}" if held else ", holding nothing"))
    people = name.sorted(e for e, cs in classes.items() if "person" in cs)
    if people:
        places = dict(rows.get("person_at", []))
        lines.append("People: " + "; ".join(_person(p, places, room_of, on, name) for p in people))
    for room in rooms + [None]:
        lines += _room_block(room, classes, room_of, on, state, name)
    broken = world.violations()
    if broken:
        lines += ["", f"Breaks the world laws ({len(broken)}):"] + [f"  {b}" for b in broken[:10]]
    return "\n".join(lines)


def _person(p: str, places: dict, room_of: dict, on: dict, name) -> str:
    where = f" at {name(places[p])}" if p in places and places[p] != room_of.get(p) else ""
    room = f" in {name(room_of[p])}" if p in room_of else ""
    hand = f", holding {', '.join(map(name, on[p]))}" if on.get(p) else ""
    return f"{name(p)}{where}{room}{hand}"


def _room_block(room, classes, room_of, on, state, name) -> list[str]:
    """One room's furniture, devices and openables with their states and contents."""
    things = [e for e, cs in classes.items() if room_of.get(e) == room and not cs & {"room", "robot", "person"}
              and (room is not None or e in on or e in state)]
    if not things:
        return []
    out = ["", name(room) if room else "(in no room)"]
    for thing in name.sorted(things):
        label = name(thing) + (f" [{state[thing]}]" if thing in state else "")
        contents = name.sorted(on.get(thing, []))
        out.append(f"  {label}" + (": " + ", ".join(map(name, contents)) if contents else ""))
    return out
