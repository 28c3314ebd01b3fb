categories: [office]
rooms: &r
  office:
    next: *r
