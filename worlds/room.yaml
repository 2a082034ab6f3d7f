# A floor plan seen from above: two rooms joined by a door, a few things.
name: Two rooms
view: top
size: [10, 6]
robot: {at: [1, 1], facing: east, bag: {diamond: 5}}
walls:
  - {at: [6, 1], side: west}
  - {at: [6, 2], side: west}
  - {at: [6, 4], side: west}
  - {at: [6, 5], side: west}
  - {at: [6, 6], side: west}
  - {at: [3, 4]}
things:
  - {id: table, type: table, color: brown, at: [3, 2]}
  - {id: red_block, type: block, color: red, on: table}
  - {id: box, type: box, color: blue, at: [8, 5]}
  - {id: ball, type: ball, color: yellow, at: [9, 2]}
  - {id: green_block, type: block, color: green, size: large, at: [5, 5]}
  - {id: pyramid, type: pyramid, color: red, on: green_block}
