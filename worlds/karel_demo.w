Dimension: (7, 5)
Wall: (3, 1); west
Wall: (3, 2); west
Wall: (5, 3); south
Wall: (6, 3); south
Beeper: (2, 4); 1
Beeper: (4, 1); 3
Beeper: (6, 5); 2
Color: (7, 1); green
Karel: (1, 1); east
BeeperBag: INFINITY
Speed: 0.75
