# expect: 1 -
# expect-text: the scene is empty
# empty file (comments only)
