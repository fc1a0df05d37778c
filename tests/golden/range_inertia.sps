body p {
  link base { inertia = diag(0, 1e-3, 1e-3) kg*m^2; mass = 1 kg }
}
