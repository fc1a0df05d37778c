body p {
  link base { shape = sphere(0.1 m); mass = 1 kg }
  link arm { parent = base; joint = revolut { axis = [0, 1, 0] }; shape = sphere(0.1 m); mass = 1 kg }
}
