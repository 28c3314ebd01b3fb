# An example site-specific layer over kb/default/conceptual-map.yaml:
#   loci::KnowledgeBase::load({"kb/default/conceptual-map.yaml", "examples/map/site-example.yaml"})
# Only the values written here change; everything else comes from the generic file.
schema: loci-knowledge/1

objects:
  classes:
    computer:
      given:
        doubleoffice: {expected_count: 2}   # the reference: two computers in a double office

connectivity:
  kitchen: {meetingroom: 0.4}   # in this building the kitchen opens onto a meeting room

detectors:
  in_room:
    computer: {true_positive: 0.9}   # a better computer detector; true_negative stays 0.8
