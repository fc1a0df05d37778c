body p {
  fixed_base = true
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
  link arm {
    parent = base
    joint = revolute { axis = [0, 1, 0]; limits = [90 deg, -90 deg] }
    shape = capsule(radius = 0.02 m, length = 1 m); mass = 1 kg
  }
}
