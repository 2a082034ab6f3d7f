# The paper's demonstration world (Figure 3): seen from the side, so the
# second coordinate is height. Karel starts at (1, 1) with a bag of diamonds;
# the blue tower at the far right is 3 high, its top at [10, 3], so a
# diamond put "on the blue tower" lands at [10, 4].
name: Karel's world
view: side
size: [12, 6]
robot: {at: [1, 1], facing: east, bag: {diamond: 10}}
things:
  - {id: box, type: box, color: red, at: [4, 1]}
  - {id: table, type: table, color: green, at: [7, 1]}
  - {id: tower, type: tower, color: blue, at: [10, 1], height: 3}
