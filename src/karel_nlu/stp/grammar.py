"""The grammar: context-free rules over the lexical categories of
lexicon.py, each paired with the semantic action (semantics.py) that builds
its meaning, and a cost for dispreferred constructions.

Words never appear here: the lexicon supplies them, so adding a verb or a
synonym to knowledge/ needs no change to this file. The rules are compiled
once into an NLTK CFG for NLTK's chart parser (parser.py).

Rule syntax: `LHS -> RHS ... : action [cost]`.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

RULES_TEXT = """
# --- utterances: commands in sequence, and questions
ROOT -> CMDS                    : first
ROOT -> CONJ CMDS               : second
ROOT -> NP                      : fragment
ROOT -> NP CONJ                 : fragment
ROOT -> QUERY                   : query
ROOT -> POLITE QUERY            : second_query
ROOT -> CLAIM                   : query

# --- questions, answered from the world
QUERY -> WHERE COP NP           : q_where
QUERY -> WHERE NP COP           : q_where_embedded
QUERY -> WHAT COP PPM           : q_what_rel
QUERY -> WHAT AUX NP CONTAIN    : q_what_contains
QUERY -> WHAT SUPPORT NP        : q_what_supports
QUERY -> WHAT COP NP PART P     : q_what_under
QUERY -> WHAT COP NP            : q_what_is
QUERY -> WHAT HOLD              : q_what_held
QUERY -> WHAT COP HOLD          : q_what_held
QUERY -> WHAT COLORN COP NP     : q_color
QUERY -> WHAT COP DET COLORN NP : q_color_of
QUERY -> HOWMANY NOM COP THERE  : q_count
QUERY -> HOWMANY NOM THERE COP  : q_count_embedded
QUERY -> HOWMANY NOM            : q_count_bare
QUERY -> HOWMANY NOM COP PPM    : q_count_rel
QUERY -> HOWMANY NOM COP THERE PPM : q_count_there_rel
QUERY -> HOWMANY NOM COP NOT PPM : q_count_not_rel
QUERY -> HOWMANY NOM AUX NP HAVE : q_count_have
QUERY -> HOWMANY NOM HOLD       : q_count_held
QUERY -> COP NP PPM             : q_yn_rel
QUERY -> COP NP NOT PPM         : q_yn_not_rel
QUERY -> COP THERE NP           : q_exists
QUERY -> COP NP HOLD NP         : q_yn_hold
QUERY -> AUX NP HAVE NP         : q_yn_have
QUERY -> AUX NP SUPPORT NP      : q_can
QUERY -> WHICH NOM COP PPM      : q_which
QUERY -> WHICH NOM COP NOT PPM  : q_which_not
QUERY -> WHAT AUX NP AUX        : q_what_did
QUERY -> WHAT HAVE NP AUX       : q_what_did
QUERY -> HAVE NP V OBJ          : q_did
QUERY -> HAVE NP V PRT OBJ      : q_did_prt
QUERY -> AUX NP V OBJ           : q_did
QUERY -> AUX NP V PRT OBJ       : q_did_prt
QUERY -> WHY AUX NP V OBJ       : q_past
QUERY -> WHY AUX NP V PRT OBJ   : q_past_prt
QUERY -> WHY                    : q_why_bare
QUERY -> WHY AUX NP AUX PRON    : q_why_that
QUERY -> WHEN AUX NP V OBJ      : q_past
QUERY -> WHEN AUX NP V PRT OBJ  : q_past_prt
QUERY -> AUX NP HAVE NP PPM     : q_own_rel

# --- statements: what `expect:` lines check, and things people tell Karel
CLAIM -> NP COP PPM             : c_rel
CLAIM -> NP COP NOT PPM         : c_not_rel
CLAIM -> NP HAVE NP             : c_have
CLAIM -> NP COP HOLD NP         : c_hold
CLAIM -> NP HOLD NP             : c_hold2
CLAIM -> THERE COP NP           : c_exists
CLAIM -> NP COP OWNER           : c_own
CLAIM -> NP COP NOT HOLD NP     : c_not_hold
CMDS -> CMD                     : seq_one
CMDS -> CMD CONJ                : seq_one
CMDS -> CMD CONJ CMDS           : seq_cons
CMDS -> CMD CMDS                : seq_cons_bare 1
CMD -> VP                       : first
CMD -> POLITE CMD               : second
CMD -> POLITE CONJ CMD          : third

# --- verb phrases; semantics checks the verb's frame and particle
VP -> V                         : vp
VP -> V OBJ                     : vp_obj
VP -> V OBJ GOAL                : vp_obj_goal
VP -> V OBJ CONJ GOAL           : vp_obj_comma_goal
VP -> V GOAL                    : vp_goal
VP -> V GOAL OBJ                : vp_goal_obj 1
VP -> V PRT                     : vp_prt
VP -> V PRT OBJ                 : vp_prt_obj
VP -> V OBJ PRT                 : vp_obj_prt
VP -> V PRT OBJ GOAL            : vp_prt_obj_goal
VP -> V OBJ PRT GOAL            : vp_obj_prt_goal
VP -> V PRT GOAL                : vp_prt_goal
VP -> V OBJ GOAL GOAL           : vp_obj_goal_goal 1
VP -> V NP OBJ                  : vp_dative

# --- objects
OBJ -> NP                       : first
OBJ -> NP CONJ NP               : obj_and

# --- noun phrases
NP -> NP0                       : first
NP -> NP PPM                    : np_rel
NP -> NP RC                     : np_rel
NP -> NP OF NP                  : np_of
NP -> NP CONJ PPM               : np_comma_rel
NP0 -> DET NOM                  : np_det
NP0 -> NOM                      : np_bare
NP0 -> QUANT NOM                : np_quant
NP0 -> QUANT DET NOM            : np_quant_det
NP0 -> NUM NOM                  : np_num
NP0 -> DET NUM NOM              : np_det_num
NP0 -> QUANT NUM NOM            : np_quant_num
NP0 -> OTHER NOM                : np_other
NP0 -> DET OTHER NOM            : np_det_other
NP0 -> PRON                     : np_pron
NP0 -> QUANT PRON               : np_quant_pron
NP0 -> CELL                     : np_cell
NP0 -> DET N CELL               : np_det_n_cell
NP0 -> N CELL                   : np_n_cell
NP0 -> DET POS                  : np_side
NP0 -> POS                      : np_side_bare 1
NP0 -> NUM OF NP                : np_num_of
NP0 -> QUANT OF NP              : np_quant_of
NOM -> N                        : nom
NOM -> MODS N                   : nom_mods
NOM -> MODS ONE                 : nom_mods_one
NOM -> ONE                      : nom_one
NOM -> N N                      : nom_compound
NOM -> MODS N N                 : nom_mods_compound
MODS -> MOD                     : first
MODS -> MOD MODS                : mods_join
MOD -> COLOR                    : mod_color
MOD -> COLOR CONJ COLOR         : mod_colors
MOD -> COLOR CONJ COLOR CONJ COLOR : mod_colors
MOD -> COLOR CONJ COLOR CONJ CONJ COLOR : mod_colors
MOD -> SIZE                     : mod_size
MOD -> POS                      : mod_pos
MOD -> SUPER                    : mod_super
MOD -> ORD                      : mod_ord
MOD -> SINGLE                   : mod_single
MOD -> OTHER                    : mod_other
MOD -> CLEAR                    : mod_clear
CELL -> LP NUM CONJ NUM RP      : cell_paren
CELL -> LP NUM NUM RP           : cell_paren2
CELL -> NUM CONJ NUM            : cell_bare 1

# --- modifiers of a noun: prepositional phrases and relative clauses
PPM -> P NP                     : ppm
PPM -> P NP CONJ NP             : ppm_two
PPM -> FROM NP                  : ppm_from
PPM -> FROM PPM                 : ppm_from_ppm
PPM -> PART PPM                 : second
PPM -> WITH NP                  : ppm_with
PPM -> MEAS P NP                : ppm_measure
PPM -> DIR                      : ppm_dir 0.5
RC -> REL PPM                   : second
RC -> REL COP PPM               : third
RC -> REL PART PPM              : third
RC -> REL COP PART PPM          : fourth
RC -> REL HOLD                  : rc_held
RC -> HOLD                      : rc_held
RC -> REL COP HOLD              : rc_held
RC -> CONJ RC                   : rc_comma
RC -> REL COP MODS              : rc_mods

# --- destinations, directions and measures
GOAL -> PP                      : first
GOAL -> NP                      : goal_here
GOAL -> TO NP                   : goal_to_np
GOAL -> WITH NP                 : goal_with
GOAL -> TO PP                   : goal_to_pp
GOAL -> DIR                     : goal_dir
GOAL -> MEAS DIR                : goal_meas_dir
GOAL -> DIR MEAS                : goal_dir_meas
GOAL -> MEAS PP                 : goal_meas_pp
GOAL -> TO MEAS DIR             : goal_to_meas_dir 1
GOAL -> MEAS TO PP              : goal_meas_to_pp
GOAL -> TO MEAS PP              : goal_to_meas_pp 0.5
PP -> P NP                      : pp
PP -> P NP CONJ NP              : pp_two
MEAS -> NUM UNIT                : meas
MEAS -> DET UNIT                : meas_det
"""

START = "ROOT"


@dataclass(frozen=True)
class Rule:
    lhs: str
    rhs: tuple[str, ...]
    action: str
    cost: float = 0


def parse_rules(text: str) -> list[Rule]:
    rules = []
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        prod, _, sem = line.partition(":")
        lhs, _, rhs = prod.partition("->")
        action, *cost = sem.split()
        rules.append(Rule(lhs.strip(), tuple(rhs.split()), action, float(cost[0]) if cost else 0))
    return rules


RULES = parse_rules(RULES_TEXT)


@lru_cache(maxsize=1)
def compiled():
    """The NLTK grammar and a map from its productions back to our rules."""
    from nltk.grammar import CFG, Nonterminal, Production

    productions = []
    by_key = {}
    for r in RULES:
        p = Production(Nonterminal(r.lhs), [Nonterminal(s) for s in r.rhs])
        productions.append(p)
        by_key[(r.lhs, r.rhs)] = r
    return CFG(Nonterminal(START), productions), by_key
