a: &outer
  b: &inner
    c: *outer
