body p {
  link support { shape = sphere(radius = 0.05 m); mass = 1 kg }
  link arm { parent = supprt; shape = sphere(0.1 m); mass = 1 kg }
}
