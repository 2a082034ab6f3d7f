# Colours: the words for each colour, and how the renderer shows it.
#   words: adjectives naming the colour (multi-word phrases allowed)
#   similar: colours it is easily taken for; a description is matched with
#            these only when nothing has the colour it names
#   style: a rich colour for the terminal
#   letter: the one-letter code of the colour in Train Robots board files
colors:
  red: {words: [red, crimson, scarlet], style: red, letter: R}
  green: {words: [green, lime], style: green, letter: G}
  blue: {words: [blue, "dark blue", navy, "navy blue", "deep blue"], style: blue, letter: B, similar: [cyan]}
  yellow: {words: [yellow, gold, golden], style: yellow, letter: Y}
  cyan: {words: [cyan, turquoise, "light blue", "sky blue", "blue sky", aqua, teal, "baby blue"], style: cyan, letter: C, similar: [blue]}
  magenta: {words: [magenta, purple, pink, violet, "light purple", "dark pink", lilac, mauve, fuchsia], style: magenta, letter: M}
  gray: {words: [gray, grey, "dark gray", "dark grey", silver], style: bright_black, letter: X, similar: [white]}
  # A white block looks light grey, and people call it so.
  white: {words: [white, "light gray", "light grey", "off white"], style: white, letter: W, similar: [gray]}
  black: {words: [black], style: black}
  orange: {words: [orange], style: dark_orange}
  brown: {words: [brown], style: orange4}
