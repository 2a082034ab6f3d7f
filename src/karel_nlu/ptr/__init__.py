"""PTR: the Predicate-to-Referent converter (the paper's sections 4.3, 4.4).

referents.py grounds descriptions in the world; spatial.py defines every
spatial concept once (a test and the places that make it true); goals.py
holds goal literals; planner.py turns goals into Karel's primitives;
interpret.py runs a whole instruction: readings -> groundings -> goals ->
plans, keeping what the world allows and ranking the rest.
"""
