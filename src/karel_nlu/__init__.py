"""karel-nlu: a robot in a grid world that understands English instructions.

The pipeline (see README): text -> STP (sentence to predicate) -> PTR
(predicate to referent: grounding, goal, plan) -> execution -> rendering.
"""

__version__ = "0.1.0"
