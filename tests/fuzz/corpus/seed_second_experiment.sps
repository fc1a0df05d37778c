experiment a {
  duration = 1 s
}
experiment b {
  duration = 2 s
}
