ground {
  model = bullet
  restitution = 2
}
