"""Evaluations that reproduce the paper's tables: ``tcar-asp eval nlu|dialogue|plans``."""
