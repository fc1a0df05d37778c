template humanoid(mass = 60 kg) {
  link pelvis { shape = box(0.2 m, 0.25 m, 0.1 m); mass = 0.5 * mass }
  link r_knee { parent = pelvis; joint = revolute { axis = [0, 1, 0] }; shape = capsule(0.04 m, 0.4 m); mass = 3 kg }
}
body robot = humanoid(mass = 60 kg)
experiment e {
  record = [robt.base.height]
}
