body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
estimator c = pd {
  kp = 30 N*m/rad
}
