"""The world Karel lives in: one model (model.py), its physical laws
(physics.py), the primitive actions (actions.py) and file formats (formats/)."""

from karel_nlu.world.model import Heading, Robot, Thing, View, Wall, World

__all__ = ["Heading", "Robot", "Thing", "View", "Wall", "World"]
