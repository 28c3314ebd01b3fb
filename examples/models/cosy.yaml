# Parameters for flat.loci (loci query ... --kb cosy.yaml): a flat where corridors lead
# to every other room and an office seldom opens onto a kitchen.
neighbours:
  kitchen: { corridor: 2.0, office: 0.5 }
  office: { corridor: 2.0, kitchen: 0.5 }
  corridor: { kitchen: 2.0, office: 2.0 }
