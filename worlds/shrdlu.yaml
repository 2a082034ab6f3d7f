# A table of blocks in the spirit of SHRDLU's (Winograd, 1972): big and
# small blocks, pyramids, and a box holding a blue pyramid and a blue block.
# The arm moves freely above the table.
name: SHRDLU's table
view: top
size: [8, 6]
robot: {at: [1, 1], facing: north, kind: arm, name: the arm}
things:
  - {id: red_big, type: block, color: red, size: large, at: [2, 2]}
  - {id: green_cube, type: block, color: green, size: small, on: red_big}
  - {id: red_small, type: block, color: red, size: small, at: [4, 2]}
  - {id: green_big, type: block, color: green, size: large, at: [6, 3]}
  - {id: red_pyramid, type: pyramid, color: red, on: green_big}
  - {id: green_pyramid, type: pyramid, color: green, at: [3, 5]}
  - {id: blue_big, type: block, color: blue, size: large, at: [5, 5]}
  - {id: box, type: box, color: brown, at: [7, 5]}
  - {id: blue_pyramid, type: pyramid, color: blue, in: box}
  - {id: blue_small, type: block, color: blue, size: small, in: box}
