# Nouns that are not kinds of things (kinds of things are in things.yaml):
# places on the board, groups of things, the robot, the speaker, and the
# general words for "a thing". `kind` says what the PTR grounds them to:
#   region: a set of cells named by the world's geometry (corner, edge, ...)
#   cell:   a single cell (tile, square, ...); "(3, 4)" is one too
#   board:  the whole floor of the world
#   group:  a stack of things standing on one another (tower, stack, pile)
#   thing:  any thing at all ("object", "one")
#   robot:  the robot itself
#   speaker: the person typing ("me")
#   here:   where the robot is now
nouns:
  corner: {words: [corner], kind: region}
  edge: {words: [edge, border, side, margin, boundary, rim, end, perimeter], kind: region}
  centre: {words: [centre, center, middle], kind: region}
  row: {words: [row, line], kind: region}
  column: {words: [column], kind: region}
  half: {words: [half, part, area, region, section, quadrant, zone], kind: region}
  tile: {words: [tile, cell, square, space, spot, position, place, field, location, slot, point, corner square],
         kind: cell}
  board: {words: [board, floor, ground, grid, table, surface, world, tabletop, platform], kind: board}
  # A parallelepiped is the box shape that cubes stacked together make.
  stack: {words: [stack, tower, pile, heap, column, building, structure, combination, bunch, group, set,
                  parallelepiped, parallelipiped, cuboid], kind: group}
  thing: {words: [thing, object, item, piece, shape, figure, element, toy, entity], kind: thing}
  # "anything", "everything": a thing, with the determiner built in.
  anything: {words: [anything, something, "any thing", "some thing"], kind: thing}
  everything: {words: [everything, "every thing", "all things"], kind: thing}
  robot: {words: [robot, karel, yourself, you, arm, claw, gripper, hand, "robot arm", "robotic arm"],
          kind: robot}
  speaker: {words: [me, myself, us, i], kind: speaker}
  here: {words: [here, "this place", "this spot", "where you are"], kind: here}

# Units of distance, for measures like "two squares to the left".
units: {words: [square, step, space, cell, tile, block, place, position, unit, spot, column, row, field, time,
               grid, box, square space]}
