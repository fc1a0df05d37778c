ground {
  kp_z = 1 N/m
  kp_z = 2 N/m
}
