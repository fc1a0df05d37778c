# Two oscillators of the plugin kind `plugin_phase` (custom_oscillator.cc), coupled like
# NOTES.md item 2: they lock with sin(Phi*) = (w1 - w2)/(K1 + K2) = 1/3.
#   stylephase run --plugin build/examples/custom_oscillator/libsp_custom_oscillator.so \
#       examples/custom_oscillator/plugin_scene.sps

oscillator a = plugin_phase {
  omega = 5 rad/s
  initial = 0.3 rad
  input b.phase gain 1 /s
}
oscillator b = plugin_phase {
  omega = 4 rad/s
  initial = -1 rad
  input a.phase gain 2 /s
}

experiment lock {
  duration = 30 s
  step = 0.5 ms
  record_every = 10 ms
  record = [a.phase, b.phase, a.omega]
}
