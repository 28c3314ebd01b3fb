categories: [office, kitchen]
connectivity: &row
  default: *row
