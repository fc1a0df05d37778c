body p {
  link base { shape = sphere(0.1 m); mass = 1 kg }
  link arm { parent = base; joint = revolute { axis = [0, 0, 0] }; shape = sphere(0.1 m); mass = 1 kg }
}
