# Kinds of things that can be in a world: the nouns that name them and the
# physical laws they obey. src/karel_nlu/world/physics.py reads these
# properties; nothing else in the program decides what can rest on, be picked
# up by, or be put inside what.
#
#   words:      nouns naming the kind (singular; plurals are derived)
#   supports:   what may rest on top of it: all, none, or a list of kinds
#   pickable:   the robot can take it (in its gripper, or its bag if countable)
#   countable:  small items Karel keeps in its bag (diamonds, beepers)
#   container:  things can be put inside it; capacity says how many
#   solid:      it fills the space it stands in: the robot cannot pass through
#               it in a side-view world
#   height:     levels it fills when a world file does not say
#   glyph:      how the renderer draws it (ascii: when colour and Unicode are off)
types:
  block:
    words: [block, cube, brick, slab, square]
    supports: all
    pickable: true
    solid: true
    glyph: "■"
    ascii: "#"
  pyramid:
    words: [pyramid, prism, tetrahedron, triangle, cone]
    supports: none
    pickable: true
    solid: true
    glyph: "▲"
    ascii: "A"
  ball:
    words: [ball, sphere]
    supports: none
    pickable: true
    solid: true
    glyph: "●"
    ascii: "o"
  box:
    words: [box, crate, bin, basket]
    supports: all
    pickable: false
    container: true
    capacity: 8
    solid: true
    glyph: "⊔"
    ascii: "U"
  table:
    words: [table, desk]
    supports: all
    pickable: false
    solid: true
    glyph: "╥"
    ascii: "T"
  tower:
    words: [tower, pillar, column]
    supports: all
    pickable: false
    solid: true
    height: 3
    glyph: "█"
    ascii: "H"
  diamond:
    words: [diamond, gem, jewel]
    supports: [diamond]
    pickable: true
    countable: true
    solid: false
    glyph: "◆"
    ascii: "*"
  beeper:
    words: [beeper, token, coin]
    supports: [beeper]
    pickable: true
    countable: true
    solid: false
    glyph: "◉"
    ascii: "o"
