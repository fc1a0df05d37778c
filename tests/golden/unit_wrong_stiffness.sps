ground {
  kp_z = 30 ms
}
