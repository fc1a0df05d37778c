ground {
  link foot { mass = 1 kg }
}
