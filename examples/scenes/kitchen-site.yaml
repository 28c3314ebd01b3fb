# A site's knowledge layered over kb/default/conceptual-map.yaml (illustrative values,
# for examples/scenes/book_and_cup.json): in this site, cups are kept in cupboards.
#   loci scene examples/scenes/book_and_cup.json --kb kb/default/conceptual-map.yaml \
#     --kb examples/scenes/kitchen-site.yaml
schema: loci-knowledge/1
relations:
  cup:
    in: {cupboard: 0.8}
