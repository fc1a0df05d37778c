# Bullet's btMultiBody has no joint armature: check says so instead of the run.
body p {
  fixed_base = true
  link s { shape = sphere(0.05 m); mass = 1 kg }
  link a { parent = s; joint = revolute { axis = [0, 1, 0]; armature = 0.01 kg*m^2 }; shape = sphere(0.05 m); mass = 1 kg }
  link z { parent = a; joint = revolute { axis = [0, 1, 0]; armature = 0 kg*m^2 }; shape = sphere(0.05 m); mass = 1 kg }
}
