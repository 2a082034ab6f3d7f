"""STP: the Sentence-to-Predicate converter (the paper's section 4.2).

text -> tokens (tokens.py) -> parse chart (grammar.py, parser.py) ->
predicates (semantics.py, predicate.py). `convert(text)` in convert.py is
the entry point; it returns every reading, ranked, and leaves the choice
between them to the world (the PTR).
"""
