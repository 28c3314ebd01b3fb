categories: *nope
