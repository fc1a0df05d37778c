body p {
  link base { shape = sphere(0.1 m); mass = 1 kg }
  link hand { parent = arm; shape = sphere(0.1 m); mass = 1 kg }
  link arm { parent = base; shape = sphere(0.1 m); mass = 1 kg }
}
