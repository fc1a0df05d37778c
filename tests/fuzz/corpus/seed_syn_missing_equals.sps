ground {
  kp_z 3000 N/m
}
