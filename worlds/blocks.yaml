# An 8x8 board of coloured stacks, like the Train Robots scenes (seen from
# above; the robot arm moves freely over the board, picking from the top of
# a stack and putting on top of one).
name: Blocks board
view: top
size: [8, 8]
robot: {at: [4, 4], facing: north, kind: arm, name: the arm}
things:
  - {id: g1, type: block, color: green, at: [2, 2]}
  - {id: r1, type: block, color: red, on: g1}
  - {id: y1, type: pyramid, color: yellow, on: r1}
  - {id: b1, type: block, color: blue, at: [6, 2]}
  - {id: b2, type: block, color: blue, on: b1}
  - {id: w1, type: block, color: white, at: [7, 7]}
  - {id: m1, type: pyramid, color: magenta, at: [1, 8]}
  - {id: c1, type: block, color: cyan, at: [4, 6]}
  - {id: x1, type: block, color: gray, at: [8, 1]}
  - {id: r2, type: pyramid, color: red, on: x1}
