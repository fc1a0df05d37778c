param gain = 10 /s
experiment e {
  sweep gain in [1, 2] m
}
