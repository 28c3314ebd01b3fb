# Parameters of the shipped conceptual-map models (room_topology.loci,
# object_properties.loci) in the path-addressable form param("...") reads. The numbers
# are the original system's default knowledge (../shared/reference/original-default-
# knowledge/conceptual-map.yaml), rearranged: connectivity as a symmetric matrix (unlisted
# pairs: the model's fallback 0.1), appearance as full rows (0.88 on the listed value,
# 0.02 elsewhere), and object rates lambda = -ln(1 - P(at least one)), as the reference
# derives lambda from p(n = 0); the double office expects two computers (lambda = 2).
connectivity:
  anteroom: {bathroom: 1, hallway: 1}
  bathroom: {anteroom: 1}
  computerlab: {hallway: 0.5}
  conferencehall: {hallway: 0.25}
  doubleoffice: {hallway: 1}
  hallway: {anteroom: 1, computerlab: 0.5, conferencehall: 0.25, doubleoffice: 1, hallway: 0.5, kitchen: 0.5, meetingroom: 0.5, professorsoffice: 1, robotlab: 0.5, singleoffice: 1}
  kitchen: {hallway: 0.5}
  meetingroom: {hallway: 0.5}
  professorsoffice: {hallway: 1}
  robotlab: {hallway: 0.5}
  singleoffice: {hallway: 1}
shape:
  values: [elongated, rectangular, square]
  given_category:
    anteroom: [0.1, 0.3, 0.6]
    bathroom: [0.1, 0.3, 0.6]
    computerlab: [0.1, 0.3, 0.6]
    conferencehall: [0.1, 0.3, 0.6]
    doubleoffice: [0.1, 0.3, 0.6]
    hallway: [0.6, 0.3, 0.1]
    kitchen: [0.1, 0.3, 0.6]
    meetingroom: [0.1, 0.6, 0.3]
    professorsoffice: [0.1, 0.3, 0.6]
    robotlab: [0.1, 0.3, 0.6]
    singleoffice: [0.1, 0.6, 0.3]
size:
  values: [small, medium, large]
  given_category:
    anteroom: [0.6, 0.3, 0.1]
    bathroom: [0.6, 0.3, 0.1]
    computerlab: [0.1, 0.3, 0.6]
    conferencehall: [0.1, 0.3, 0.6]
    doubleoffice: [0.2, 0.6, 0.2]
    hallway: [0.1, 0.3, 0.6]
    kitchen: [0.1, 0.3, 0.6]
    meetingroom: [0.2, 0.6, 0.2]
    professorsoffice: [0.2, 0.6, 0.2]
    robotlab: [0.1, 0.3, 0.6]
    singleoffice: [0.2, 0.6, 0.2]
appearance:
  values: [anteroom, bathroom, hallway, kitchen, lab, meetingroom, office]
  given_category:
    anteroom: [0.88, 0.02, 0.02, 0.02, 0.02, 0.02, 0.02]
    bathroom: [0.02, 0.88, 0.02, 0.02, 0.02, 0.02, 0.02]
    computerlab: [0.02, 0.02, 0.02, 0.02, 0.88, 0.02, 0.02]
    conferencehall: [0.02, 0.02, 0.02, 0.02, 0.02, 0.88, 0.02]
    doubleoffice: [0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.88]
    hallway: [0.02, 0.02, 0.88, 0.02, 0.02, 0.02, 0.02]
    kitchen: [0.02, 0.02, 0.02, 0.88, 0.02, 0.02, 0.02]
    meetingroom: [0.02, 0.02, 0.02, 0.02, 0.02, 0.88, 0.02]
    professorsoffice: [0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.88]
    robotlab: [0.02, 0.02, 0.02, 0.02, 0.88, 0.02, 0.02]
    singleoffice: [0.02, 0.02, 0.02, 0.02, 0.02, 0.02, 0.88]
objects:
  lambda:
    anteroom: {book: 0.105361, cerealbox: 0.105361, computer: 0.105361, robot: 0.105361, stapler: 0.105361, toiletpaper: 0.105361}
    bathroom: {book: 0.133948, cerealbox: 0.105361, computer: 0.186748, robot: 0.105361, stapler: 0.105361, toiletpaper: 1.13413}
    computerlab: {book: 0.105361, cerealbox: 0.105361, computer: 0.342331, robot: 0.105361, stapler: 0.105361, toiletpaper: 0.105361}
    conferencehall: {book: 0.105361, cerealbox: 0.105361, computer: 0.105361, robot: 0.105361, stapler: 0.105361, toiletpaper: 0.105361}
    doubleoffice: {book: 0.558964, cerealbox: 0.105361, computer: 2.0, robot: 0.105361, stapler: 1.628698, toiletpaper: 0.105361}
    hallway: {book: 0.105361, cerealbox: 0.105361, computer: 0.105361, robot: 0.105361, stapler: 0.105361, toiletpaper: 0.105361}
    kitchen: {book: 0.163253, cerealbox: 0.409508, computer: 0.105361, robot: 0.105361, stapler: 0.24707, toiletpaper: 0.480972}
    meetingroom: {book: 0.105361, cerealbox: 0.105361, computer: 0.105361, robot: 0.105361, stapler: 0.105361, toiletpaper: 0.105361}
    professorsoffice: {book: 0.558964, cerealbox: 0.105361, computer: 0.865224, robot: 0.105361, stapler: 1.628698, toiletpaper: 0.105361}
    robotlab: {book: 0.105361, cerealbox: 0.105361, computer: 0.342331, robot: 1.203973, stapler: 0.105361, toiletpaper: 0.105361}
    singleoffice: {book: 0.558964, cerealbox: 0.105361, computer: 0.865224, robot: 0.105361, stapler: 1.628698, toiletpaper: 0.105361}
