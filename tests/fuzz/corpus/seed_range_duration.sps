experiment e {
  duration = -1 s
}
