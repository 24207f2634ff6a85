"""The information-state dialogue engine with OpenDial's probabilistic-rule semantics.

>>> from kille.engine import DialogueSystem, load_domain
"""

from kille.engine.readers.loader import load_domain
from kille.engine.state import Marginal
from kille.engine.system import DialogueSystem, Module

__all__ = ["DialogueSystem", "Marginal", "Module", "load_domain"]
