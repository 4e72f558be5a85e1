"""The HuRIC corpus (reading ``.hrc`` files, the compact copy kept under ``frames/corpus``) and the hand-written
examples under ``frames/examples``."""

from .model import Command, Dependency, Entity, Frame, FrameElement, Grounding, Token
from .examples import read_examples, training_corpus
from .store import load_corpus

__all__ = ["Command", "Dependency", "Entity", "Frame", "FrameElement", "Grounding", "Token", "load_corpus",
           "read_examples", "training_corpus"]
