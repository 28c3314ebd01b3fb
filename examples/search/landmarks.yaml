# A layer over kb/default/conceptual-map.yaml for object search: the landmark classes of
# the relation priors (relations/book/..., relations/box/...) as object classes, so that
# the conceptual map gives P(a table in this area) and the derived search problem can
# put the book on a table it has not seen yet:
#   loci search problem --kb kb/default/conceptual-map.yaml --kb examples/search/landmarks.yaml ...
# Illustrative values (not from the reference): P(at least one) per category; the
# categories not listed take objects/default_presence (0.1) of the generic file.
schema: loci-knowledge/1

objects:
  classes:
    table:
      given:
        computerlab: 0.9
        conferencehall: 0.95
        doubleoffice: 0.9
        hallway: 0.2
        kitchen: 0.9
        meetingroom: 0.95
        professorsoffice: 0.9
        robotlab: 0.9
        singleoffice: 0.85
    bookcase:
      given:
        computerlab: 0.3
        doubleoffice: 0.7
        hallway: 0.15
        meetingroom: 0.3
        professorsoffice: 0.9
        robotlab: 0.3
        singleoffice: 0.7
    box:
      given:
        computerlab: 0.5
        doubleoffice: 0.4
        kitchen: 0.3
        professorsoffice: 0.4
        robotlab: 0.6
        singleoffice: 0.4
    crate:
      given:
        computerlab: 0.3
        kitchen: 0.2
        robotlab: 0.5
    shelves:
      given:
        bathroom: 0.3
        computerlab: 0.6
        kitchen: 0.7
        robotlab: 0.6
