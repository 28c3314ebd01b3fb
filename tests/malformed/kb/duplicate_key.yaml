categories: [office]
shape:
  values: [a, b]
  values: [c]
