experiment e {
  step = 1 m
}
