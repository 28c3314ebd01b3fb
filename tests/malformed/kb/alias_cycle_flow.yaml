a: &c {k: *c}
