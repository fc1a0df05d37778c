import "inc/nope.sps"
body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
