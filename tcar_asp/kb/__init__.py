"""The RDF world model: loading, SPARQL, translation into the planner's fluents, safe updates."""

from .world import TCAR, World, load_world

__all__ = ["TCAR", "World", "load_world"]
