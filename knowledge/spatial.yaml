# Spatial words. Two sections:
#
# concepts: the base spatial concepts: the paper's Table 2 (right-hand
#   column) plus on, in, near, between, nearest, farthest, the compass
#   directions, up, down, from and to. Each one is defined exactly once, as a
#   test and as the places that make it true, in src/karel_nlu/ptr/spatial.py;
#   `landmarks` says how many landmarks it relates to.
#
# relations: the words and phrases people use, each naming a base concept
#   (Table 2: forward -> front, coincides -> overlap). Phrases are matched as
#   one token ("on top of", "next to", "in front of"). How a phrase is used
#   follows from its words:
#     - a phrase ending in of / to / with / from takes a landmark ("left of the box");
#     - a relation marked `direction: true` also works alone as a direction
#       ("move left", "two squares forward");
#     - a phrase beginning with "to " is a path to that place, printed as
#       to(, , left(, , the box)) the way the paper prints "to the left of".
concepts:
  parallel: {landmarks: 1}
  align: {landmarks: 1}
  left: {landmarks: 1}
  right: {landmarks: 1}
  next to: {landmarks: 1}
  centre: {landmarks: 1}
  front: {landmarks: 1}
  back: {landmarks: 1}
  above: {landmarks: 1}
  below: {landmarks: 1}
  at: {landmarks: 1}
  beside: {landmarks: 1}
  overlap: {landmarks: 1}
  on: {landmarks: 1}
  in: {landmarks: 1}
  near: {landmarks: 1}
  between: {landmarks: 2}
  nearest: {landmarks: 1}
  farthest: {landmarks: 1}
  north: {landmarks: 1}
  south: {landmarks: 1}
  east: {landmarks: 1}
  west: {landmarks: 1}
  up: {landmarks: 0}
  down: {landmarks: 0}
  from: {landmarks: 1}
  to: {landmarks: 1}

relations:
  # --- the paper's Table 2
  parallel: {words: ["parallel to", "parallel with"], concept: parallel}
  align: {words: ["aligned with", "aligned to", "in line with", "level with", "in a line with"],
          concept: align}
  left: {words: [left, "left of", "left to", "left from", "on the left of", "on the left side of",
                 "to the left side of", "on the left hand side of", "to the left hand side of",
                 "the left side of", "left side of", "the left of", leftwards, leftward, "to the left",
                 "to the left of", "on the left", "to left", "to left of", "on left of", "on left side of", "on left",
                 "in the left", "at the left"],
         concept: left, direction: true}
  right: {words: [right, "right of", "right to", "right from", "on the right of", "on the right side of",
                  "to the right side of", "on the right hand side of", "to the right hand side of",
                  "the right side of", "right side of", "the right of", rightwards, rightward,
                  "to the right", "to the right of", "on the right", "to right", "to right of",
                  "on right of", "on right side of", "on right", "in the right", "at the right"],
          concept: right, direction: true}
  next to: {words: ["next to", "adjacent to", "by the side of", "alongside"], concept: next to}
  centre: {words: ["in the centre of", "in the center of", "in the middle of", "at the centre of",
                   "at the center of", "at the middle of", "to the centre of", "to the center of",
                   "to the middle of"],
           concept: centre}
  front: {words: ["in front of", "front of", "at the front of", "to the front of", "the front of"],
          concept: front}
  back: {words: [behind, "back of", "in back of", "at the back of", "to the back of", "the back of"],
         concept: back}
  forward: {words: [forward, forwards, ahead, frontward, frontwards, "to the front"],
            concept: front, direction: true}
  backward: {words: [backward, backwards, back, rearward, rearwards, "to the back"],
             concept: back, direction: true}
  above: {words: [above, over, "over the top of"], concept: above}
  below: {words: [below, under, beneath, underneath], concept: below}
  at: {words: [at], concept: at}
  coincides: {words: ["coinciding with", "coincides with", "coincident with"], concept: overlap}
  beside: {words: [beside, besides, by], concept: beside}
  overlap: {words: ["overlapping with", "overlapping"], concept: overlap}
  # --- support and containment
  on: {words: ["on", onto, "on to", "on top of", "on the top of", atop, upon, "to the top of",
               "at the top of", "on top off", "top of", "onto the top of", "to top of", "the top of"],
       concept: on}
  in: {words: [in, into, inside, within, "inside of", "in to"], concept: in}
  near: {words: [near, "near to", "close to", nearby, "in the vicinity of"], concept: near}
  between: {words: [between, "in between"], concept: between}
  nearest: {words: [nearest, closest, "nearest to", "closest to", "the closest to", "the nearest to", "closer to", "nearer to", "closest from", "nearest from",
                    "most near to", "most close to", "near most to"],
            concept: nearest}
  farthest: {words: ["farthest from", "furthest from", "farthest to", "furthest to", "farther from",
                     "further from", "most far from", "far from", "away from"],
             concept: farthest}
  # --- compass directions (top view: north is up)
  north: {words: [north, "north of", northwards, northward, "to the north of", "to the north"],
          concept: north, direction: true}
  south: {words: [south, "south of", southwards, southward, "to the south of", "to the south"],
          concept: south, direction: true}
  east: {words: [east, "east of", eastwards, eastward, "to the east of", "to the east"],
         concept: east, direction: true}
  west: {words: [west, "west of", westwards, westward, "to the west of", "to the west"],
         concept: west, direction: true}
  up: {words: [up, upwards, upward], concept: up, direction: true}
  down: {words: [down, downwards, downward, "straight down", "below"], concept: down, direction: true}
  from: {words: [from, "off", "off of", "from on top of", "from the top of", "from top of", "from on",
                 "from above", "from within", "from inside", "out of", "from on top", "from off"],
         concept: from}
  to: {words: [to, towards, toward, "over to", "across to", "up to", "as far as"], concept: to}
