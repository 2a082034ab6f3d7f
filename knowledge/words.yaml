# Function words and modifiers: everything the grammar needs besides verbs,
# nouns and spatial words. Each list is a lexical category of the grammar
# (src/karel_nlu/stp/grammar.py); adding a word here never needs code.

determiners:
  definite: [the, this, that, these, those, its, your, my]
  indefinite: [a, an, some]
  any: [any, anything]
  "no": ["no", "not a", "not any", "not one"]
quantifiers:
  all: [all, every, each, both, "all of", "each of", "both of", "every one of", "all the"]
numbers:
  one: [one, 1]
  two: [two, 2, a couple of, a pair of, couple]
  three: [three, 3]
  four: [four, 4]
  five: [five, 5]
  six: [six, 6]
  seven: [seven, 7]
  eight: [eight, 8]
  nine: [nine, 9]
  ten: [ten, 10]
ordinals:
  1: [first, 1st]
  2: [second, 2nd]
  3: [third, 3rd]
  4: [fourth, 4th]
  5: [fifth, 5th]
  6: [sixth, 6th]
  7: [seventh, 7th]
  8: [eighth, 8th]
  9: [ninth, 9th]
  10: [tenth, 10th]
  -1: [last, final]
sizes:
  small: [small, little, tiny, smaller]
  large: [large, big, huge, larger, bigger, giant]
  medium: [medium, "medium sized", "medium-sized"]

# Superlatives pick one thing out of those matching the rest of a
# description. `concept` is the spatial concept (spatial.yaml) or measure it
# maximises; `landmark` is what it is measured against when the sentence says
# nothing ("the nearest block": nearest to the robot).
superlatives:
  leftmost: {words: [leftmost, "left most", "most left", "furthest left", "farthest left"], concept: left}
  rightmost: {words: [rightmost, "right most", "most right", "furthest right", "farthest right"],
              concept: right}
  topmost: {words: [topmost, "top most", uppermost, highest, "upper most"], concept: up}
  bottommost: {words: [bottommost, lowest, lowermost, "bottom most"], concept: down}
  frontmost: {words: [frontmost, "front most", foremost], concept: front}
  backmost: {words: [backmost, "back most", hindmost, rearmost], concept: back}
  nearest: {words: [nearest, closest, "most near", "near most"], concept: nearest}
  farthest: {words: [farthest, furthest, "most distant", "far most", "farthest away"], concept: farthest}
  biggest: {words: [biggest, largest, tallest], concept: big}
  smallest: {words: [smallest, tiniest, shortest], concept: small}

# Position words that modify a noun: on a region they say which one ("the
# top left corner", "the left edge"); on a thing they pick the one furthest
# that way ("the left grey cube"). A top view is seen by a viewer at its
# south edge looking north, as the robot sees it: the front (top, far side)
# is north, the back (bottom, near side) is south.
positions:
  left: [left, "left hand", "left-hand", lefthand]
  right: [right, "right hand", "right-hand", righthand]
  front: [front, far, north, northern, "far side"]
  back: [back, near, rear, south, southern, "near side"]
  # Of a region, top and bottom are north and south, as the map is drawn;
  # of things in a stack, the upper and the lower one.
  top: [top, upper, uppermost]
  bottom: [bottom, lower, lowest, botton]
  centre: [centre, center, middle, central]
  east: [east, eastern]
  west: [west, western]

# "of", which joins a noun to another: "the corner of the board", "a stack of blocks".
of: [of]
# "with": "the block with the pyramid on it"; "align the claw with the ball".
with: [with, "that has", "which has", "having"]

# Words for a thing with nothing on top of it.
clear: [clear, free, vacant, exposed, empty, uncovered, unoccupied, available, bare, "free standing"]

# Words for a thing standing alone (not in a stack) or being one of a kind.
single: [single, individual, lone, alone, isolated, solitary, "on its own", separate, loose, standalone]
# "another red block": a red block other than the one just spoken of.
other: [other, another, remaining]

pronouns:
  it: [it, itself]
  them: [them, they, these, those, "all of them", "both of them"]
  that: [that, this, "that one", "this one", "the same one", "the same"]
  one: [one]
  ones: [ones]

# Words that introduce a relative clause or a reduced one.
relative: [that, which, who, "that is", "which is", "that are", "which are", "who is",
           "which has been", "that has been", "which was", "that was", "which is currently", "that is currently"]
copula: [is, are, was, were, be, been, being, am]
participles: [placed, sitting, standing, located, lying, resting, positioned, kept, sat, situated, found, supported,
              laying, sits, stands, lies, rests, stacked, piled, perched, built, staying, remaining, waiting]
# Verbs people use to speak of what the robot holds.
holding: [holding, "are holding", "you are holding", "you hold", "in your hand", "are you holding",
          "do you hold", "is in your hand", "is in your gripper", "are you carrying",
          "in the gripper", "in your gripper", "in the claw", "you have", "you have got", carrying, "you carry",
          "you are carrying", held, "being held", "currently holding"]

# Questions. Each list is a grammar category: WHERE, WHAT, WHICH, HOWMANY,
# WHY (question words), AUX (auxiliaries), HAVE (possession), THERE
# (existential), NOT, COLORN (the noun "colour"), SUPPORT and OWNER.
questions:
  where: [where, "where exactly"]
  what: [what, "what things", "what objects"]
  which: [which, "which one of the", "which of the"]
  how many: ["how many", "what number of", "how much"]
  why: [why, "for what reason", "how come"]
  when: [when, "at what point"]
auxiliaries: [do, does, did, done, doing, can, could, will, would, may, might, should, "is it possible that"]
have: [have, has, had, own, owns, possess, possesses, "have got", "has got", carry, carries]
there: [there]
negation: [not, no, "not in", never]
colour nouns: [colour, color, "colour of", "color of", shade]
support: [support, "hold up", bear, carry, "stand on", "sit on", "rest on", "be on", "go on", supports,
          "holds up", bears]
contain: [contain, contains, "have in it", "has in it", "hold inside", "holds inside", "have inside",
          "has inside"]
owner: {speaker: [mine, "my own", "for me"], robot: [yours, "your own"]}

# Ways of asking politely, and words that add nothing to an instruction.
polite: ["tell me", "can you tell me", "could you tell me", "please tell me", "do you know", "i wonder",
         "can you", "could you", "would you", "will you", "can you please", "could you please",
         "would you please", "will you please", "please can you", "please could you", "i want you to",
         "i would like you to", "i need you to", "you should", "you must", "you need to",
         "go ahead and", "try to", "be so kind as to", ok, okay, so, robot, karel, hey, hi, hello,
         well, "now please", "please just", "i want to", "you can", "i would like to"]
# Greetings, answered as such before Karel says what it can do.
greetings: [hello, hi, hey, "good morning", "good afternoon", "good evening", greetings, howdy]

# Fillers are dropped before parsing; keep out any word with another use.
fillers: [just, exactly, carefully, slowly, gently, quickly, directly, immediately, simply, precisely, currently,
          initially, "right now", "for me", "as well", also, again, "once more", still, already, actually,
          only, "if you can", "if possible", "thank you", thanks, please, kindly, safely, completely, fully,
          "at once", um, uh, er, hmm, almost, roughly, approximately, nearly, pls, plz, asap,
          "as soon as possible"]
conjunctions: [and, then, "and then", "after that", afterwards, next, ",", ";", ".", "and also", "followed by",
               "and now", now, "and finally", finally, "after which", ", then", ", and", ". then", "and next"]
