# The first link may be called `base` (its signals are the body's base signals); a second
# link `base` would publish b.base.pos twice.
body b {
  link pelvis { shape = sphere(0.1 m); mass = 1 kg }
  link base { parent = pelvis; joint = fixed; shape = sphere(0.05 m); mass = 1 kg }
}
body ok { link base { shape = sphere(0.1 m); mass = 1 kg } }
