# The phase of the style-phase adaptive pattern generator (paper Eq. 6) as a scene-language
# oscillator type, used by imitation_setup.sps:
#   dphi/dt = omega0 + domega + k_h(t) sin(observed - phi - offset) + k_r sin(cop - phi - cop_offset)
#   d domega/dt = adapt k_h(t) sin(observed - phi - offset)
# with k_h(t) = k_h from t_on on (0 before). adapt = 0 is Eq. 6 as printed (domega stays 0);
# adapt > 0 is our extension: the observation term also adapts the natural frequency, as in an
# adaptive-frequency oscillator, so the locked offset against an observation running at another
# speed, asin((omega_h - omega0 - CoP term) / k_h), decays with time constant about 1 / adapt.
# Outputs: phase, and omega = omega0 + domega. Checked against the built-in `phase` oscillator
# and the locked-state formula by tests/cli/walking.sh (tests/cli/style_phase_pg_check.sps).
oscillator_type style_phase_pg(omega0 = 1, k_h = 0, k_r = 0, adapt = 0, t_on = 0, offset = 0, cop_offset = 0) {
  state phi = 0
  state domega = 0          # the adapted change of the natural frequency
  input observed            # the observation's estimated phase (model coordinates)
  input cop                 # the CoP phase
  d phi / dt = omega0 + domega + when(t > t_on, k_h, 0) * sin(observed - phi - offset) + k_r * sin(cop - phi - cop_offset)
  d domega / dt = when(t > t_on, adapt * k_h, 0) * sin(observed - phi - offset)
  output phase = phi
  output omega = omega0 + domega
}
