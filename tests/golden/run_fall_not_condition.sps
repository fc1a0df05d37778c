# A number is not a stop condition: it "fell" at t = 0.
body b { position = [0, 0, 1] m; link l { shape = sphere(0.1 m); mass = 1 kg } }
experiment e {
  fall when b.base.height - 0.5 m
  fall when b.base.height < 0.5 m || after(t > 3 s)
  fall when when(t > 1 s, b.base.height < 0.2 m, false)
}
