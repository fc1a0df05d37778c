# A template parameter that is an expression (a typo for `mass = 60 kg`) is reported at the
# template; instantiating the template must not crash (found by fuzz_compile).
template humanoid(mass > 60 kg) {
  link pelvis { shape = box(0.2 m, 0.25 m, 0.1 m); mass = 0.5 * mass }
}
body robot = humanoid(mass = 60 kg)
body user = humanoid()
