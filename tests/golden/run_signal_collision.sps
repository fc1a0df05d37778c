# A contact point named like its link, and a moving link named `joints`, publish a name twice.
ground { model = spring_damper }
body b {
  link foot { shape = sphere(0.1 m); mass = 1 kg; contact foot = [0, 0, -0.1] m }
  link joints { parent = foot; joint = revolute { axis = [0, 1, 0] }; shape = sphere(0.05 m); mass = 1 kg }
}
