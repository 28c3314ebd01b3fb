categories: [office]
objects:
  a/b: 1
