"""The HuRIC corpus: reading ``.hrc`` files and the compact copy kept under ``frames/corpus``."""

from .model import Command, Dependency, Entity, Frame, FrameElement, Grounding, Token
from .store import load_corpus

__all__ = ["Command", "Dependency", "Entity", "Frame", "FrameElement", "Grounding", "Token", "load_corpus"]
