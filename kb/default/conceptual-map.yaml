# The conceptual map's default (long-term) knowledge, in loci's schema (docs/knowledge-base.md).
# Converted value by value from the original CogX/Dora system's default knowledge
# (default_knowledge-semmap.xml and cvap-semmap.txt, as transcribed for the loci project).
# Conversion notes:
#  - the original's near-uniform default rows (0.33333 x 3, 0.143 x 7) are written 'uniform';
#  - appearance rows "0.88 on the listed value, 0.02 on each other" are {mode: value, p: 0.88};
#  - object presence probabilities are P(at least one object); loci derives lambda = -ln(1 - p).
#    A site file may give {expected_count: 2} instead (the reference's two computers in a
#    double office); this generic file keeps the original's numbers.
schema: loci-knowledge/1

categories: [anteroom, bathroom, computerlab, conferencehall, doubleoffice, hallway, kitchen, meetingroom, professorsoffice, robotlab, singleoffice]

# Symmetric potentials phi(c1, c2) between the categories of areas joined by a door.
connectivity:
  default: 0.1
  anteroom: {bathroom: 1, hallway: 1}
  computerlab: {hallway: 0.5}
  conferencehall: {hallway: 0.25}
  doubleoffice: {hallway: 1}
  hallway: {hallway: 0.5, kitchen: 0.5, meetingroom: 0.5, professorsoffice: 1, robotlab: 0.5, singleoffice: 1}

# p(value | category) of each property of an area.
properties:
  shape:
    values: [elongated, rectangular, square]
    default: uniform
    given:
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
    default: uniform
    given:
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
    default: uniform
    given:
      anteroom: {mode: anteroom, p: 0.88}
      bathroom: {mode: bathroom, p: 0.88}
      computerlab: {mode: lab, p: 0.88}
      conferencehall: {mode: meetingroom, p: 0.88}
      doubleoffice: {mode: office, p: 0.88}
      hallway: {mode: hallway, p: 0.88}
      kitchen: {mode: kitchen, p: 0.88}
      meetingroom: {mode: meetingroom, p: 0.88}
      professorsoffice: {mode: office, p: 0.88}
      robotlab: {mode: lab, p: 0.88}
      singleoffice: {mode: office, p: 0.88}

# Poisson object counts: per class and category, P(at least one object in the room).
objects:
  default_presence: 0.1
  classes:
    book:
      search_cost: 200
      given:
        anteroom: 0.1
        bathroom: 0.12536459
        computerlab: 0.1
        conferencehall: 0.1
        doubleoffice: 0.42819896
        hallway: 0.1
        kitchen: 0.15062384
        meetingroom: 0.1
        professorsoffice: 0.42819896
        robotlab: 0.1
        singleoffice: 0.42819896
    cerealbox:
      search_cost: 200
      given:
        anteroom: 0.1
        bathroom: 0.1
        computerlab: 0.1
        conferencehall: 0.1
        doubleoffice: 0.1
        hallway: 0.1
        kitchen: 0.33602318
        meetingroom: 0.1
        professorsoffice: 0.1
        robotlab: 0.1
        singleoffice: 0.1
    computer:
      search_cost: 200
      given:
        anteroom: 0.1
        bathroom: 0.170347
        computerlab: 0.28988653
        conferencehall: 0.1
        doubleoffice: 0.8790428
        hallway: 0.1
        kitchen: 0.1
        meetingroom: 0.1
        professorsoffice: 0.5790428
        robotlab: 0.28988653
        singleoffice: 0.5790428
    robot:
      search_cost: 200
      given:
        anteroom: 0.1
        bathroom: 0.1
        computerlab: 0.1
        conferencehall: 0.1
        doubleoffice: 0.1
        hallway: 0.1
        kitchen: 0.1
        meetingroom: 0.1
        professorsoffice: 0.1
        robotlab: 0.7
        singleoffice: 0.1
    stapler:
      search_cost: 200
      given:
        anteroom: 0.1
        bathroom: 0.1
        computerlab: 0.1
        conferencehall: 0.1
        doubleoffice: 0.8038152
        hallway: 0.1
        kitchen: 0.21891372
        meetingroom: 0.1
        professorsoffice: 0.8038152
        robotlab: 0.1
        singleoffice: 0.8038152
    toiletpaper:
      search_cost: 200
      given:
        anteroom: 0.1
        bathroom: 0.6782982
        computerlab: 0.1
        conferencehall: 0.1
        doubleoffice: 0.1
        hallway: 0.1
        kitchen: 0.38181776
        meetingroom: 0.1
        professorsoffice: 0.1
        robotlab: 0.1
        singleoffice: 0.1

# Detector true-positive / true-negative rates. in_room: "is there a <class> in this room?",
# the conceptual map's detections; on_table: detection on a table (object search).
detectors:
  default: {true_positive: 0.8, true_negative: 0.8}
  in_room:
    book: {true_positive: 0.9, true_negative: 0.7}
  on_table:
    book: {true_positive: 0.95, true_negative: 0.75}

# Class-pair priors of object search: P(trajector ON / IN landmark class) = the
# probability that an object of the trajector class, in a room that also holds an object
# of the landmark class, is directly ON (supported by) or IN (contained in) one of them.
# Not part of the original's default knowledge: seeded from the initial configuration
# probabilities of the reference's robot experiment (object-search paper, Table I),
# conditioned on the room. There the book is in room 1 with 0.55, always on or in
# something: ON small_bookcase 0.30, IN small_bookcase 0.05, IN large_bookcase 0.05,
# IN box 0.15 (of which ON table1 0.05: "book ON table1" 0.05 is all inside the box);
# in room 2 with 0.40: ON table2 0.05, IN crate 0.30, IN shelves 0.05. So
#   book ON bookcase 0.30 / 0.55, book IN bookcase (0.05 + 0.05) / 0.55,
#   book IN box 0.15 / 0.55, book ON table 0.05 / 0.40 (room 2: room 1 has no direct
#   ON table), book IN crate 0.30 / 0.40, book IN shelves 0.05 / 0.40,
#   box ON table 0.05 / 0.15 (of the book-in-box mass, the share with the box on table1).
relations:
  default: {on: 0.0, in: 0.0}
  book:
    on: {bookcase: 0.545, table: 0.125}
    in: {bookcase: 0.182, box: 0.273, crate: 0.75, shelves: 0.125}
  box:
    on: {table: 0.333}
