body p {
  fixed_base = true
}
