# Verbs. Two sections:
#
# atomic: the base verbs every instruction reduces to (the paper's Table 1
#   right-hand column, plus put, drop, align and turn), each with the action
#   schema the PTR carries out for it (src/karel_nlu/ptr/schemas.py):
#     take    get the object into the gripper (or the bag, if countable)
#     keep    hold the object (taking it first if needed) and carry it to the goal
#     place   take the object if needed, bring it to the goal, let go there
#     drop    let go of the object: at the goal if one is given, else here
#     travel  the robot itself goes to the goal (or by the measure given)
#     turn    the robot turns (left, right, around, to a heading or to face a thing)
#     release open the gripper: what it holds goes down here
#     grasp   close the gripper on what is here
#     create  take an item out of the bag and put it at the goal
#     align   the robot lines up with the goal
#     collect pick up every object named, in a short route
#     build   stack things into a kind the user defined ("a steeple")
#
# verbs: the words people use, each reducing to atomic verbs (Table 1).
#   words:    base forms; "pick up" is the verb "pick" with the particle "up",
#             which may also follow the object ("pick the ball up")
#   base:     the atomic verbs it reduces to, in order
#   frame:    argument patterns it takes: "object goal", "object", "goal", "none"
#   goal:     the destination when a sentence gives none (e.g. "put down": here)
#   with:     true when "with" can name the goal ("align the claw with the ball")
#   forms:    irregular inflections of the entry's own word (took, taken);
#             regular ones are derived for every word
# Words that may follow a verb as its particle, also after the object
# ("pick the ball up", "make a diamond appear").
particles: [up, down, off, back, around, away, over, out, appear]

atomic:
  position: {action: place}
  move: {action: place}
  close: {action: grasp}
  rotate: {action: turn}
  appear: {action: create}
  open: {action: release}
  hold: {action: keep}
  lift: {action: take}
  put: {action: place}
  drop: {action: drop}
  align: {action: align}
  collect: {action: collect}
  build: {action: build}

verbs:
  # --- the paper's Table 1
  position: {words: [position, reposition], base: [position], frame: [object goal]}
  move: {words: [move, shift, slide, push, transfer, relocate, displace, "move over"], base: [move],
         frame: [object goal, goal, object], forms: [moved, moving]}
  close: {words: [close, shut], base: [close], frame: [none, object]}
  turn around: {words: ["turn around", "spin around", "rotate around", "turn round", "about face", "turn back"],
                base: [rotate], frame: [none], goal: back}
  rotate: {words: [rotate, turn, spin], base: [rotate],
           frame: [goal, none], forms: [turned]}
  appear: {words: [appear], base: [appear], frame: [goal]}
  go: {words: [go, walk, travel, drive, head, fly, proceed, come, roll], base: [move],
       frame: [goal], forms: [went, gone, came]}
  step: {words: [step], base: [move], frame: [goal, none]}
  go back: {words: ["go back", "come back", "step back", "move back", "back up"], base: [move],
            frame: [none, goal, object], goal: back}
  open: {words: [open], base: [open], frame: [none, object]}
  carry: {words: [carry], base: [lift, hold], frame: [object goal, object], forms: [carried]}
  hold: {words: [hold, keep, "hold on to", "keep hold of"], base: [hold], frame: [object, object goal],
         forms: [held]}
  lift: {words: [lift, raise, "lift up", "raise up"], base: [lift], frame: [object, object goal]}
  pick: {words: [pick], base: [lift], frame: [object, object goal]}
  pick up: {words: ["pick up"], base: [lift], frame: [object, object goal]}
  # --- what people say to such robots
  take: {words: [take, grab, get, fetch, seize, grasp, grip, snatch, "take up", "take off", "get off",
                 "pull off", "take away", remove, "pick off", clutch, catch, "grab hold of",
                 "take hold of", "get hold of", "pick out"],
         base: [lift], frame: [object, object goal], forms: [took, taken, got, gotten, caught]}
  put: {words: [put, place, set, lay, deposit, leave, stand, rest, "put back", "place back", "set back",
                insert, land, settle, load, stick, pop],
        base: [put], frame: [object goal], forms: [laid, stood, stuck]}
  put down: {words: ["put down", "set down", "lay down", "place down", "leave down", "lower down"],
             base: [put], frame: [object, object goal], goal: down}
  drop: {words: [drop, release, "let go of", "let go", dump, "drop off", unload],
         base: [drop], frame: [object, object goal, none], forms: [dropped]}
  lower: {words: [lower], base: [drop], frame: [object, object goal]}
  stack: {words: [stack, pile, heap, "stack up", "pile up"], base: [put], frame: [object goal]}
  bring: {words: [bring, "bring back"], base: [move], frame: [object goal, object], goal: robot,
          forms: [brought]}
  give: {words: [give, hand, pass], base: [move], frame: [object goal, object], goal: robot, forms: [gave, given]}
  collect: {words: [collect, gather, "pick up all", "round up", "clean up", "tidy up"], base: [collect],
            frame: [object, object goal]}
  face: {words: [face, "look at", "turn to", "turn towards", "turn toward", point], base: [rotate],
         frame: [object, goal]}
  align: {words: [align, "line up"], base: [align], frame: [object goal, goal], with: true}
  make appear: {words: ["make appear"], base: [appear], frame: [object goal]}
  build: {words: [build, construct, assemble, "put together", erect], base: [build], frame: [object goal, object],
          forms: [built]}
