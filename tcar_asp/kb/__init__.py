"""The RDF world model: loading, SPARQL, translation into the planner's fluents, laws, safe updates, stores."""

from .fluents import mappings, world_facts, world_fluents
from .laws import Change
from .world import TCAR, World, load_world

__all__ = ["TCAR", "Change", "World", "load_world", "mappings", "world_facts", "world_fluents"]
