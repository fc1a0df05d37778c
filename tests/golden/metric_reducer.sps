body p {
  link base { shape = sphere(radius = 0.1 m); mass = 1 kg }
}
experiment e {
  metric h = p.base.height
  metric g = maen(p.base.height)
}
