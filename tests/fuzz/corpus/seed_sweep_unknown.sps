param gain = 10 /s
experiment e {
  sweep gian in [1, 2] /s
}
