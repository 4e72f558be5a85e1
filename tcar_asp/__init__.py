"""tcar-asp: natural-language robot instructions to plans, as one answer set program.

The engine holds no domain words: frames, questions, task templates, actions
and worlds live in the editable files under ``frames/``, ``rules/`` and ``kb/``.
"""

__version__ = "0.1.0"
