# Checks of scenes/style_phase_pg.sps (the imitation's pattern-generator phase), run by
# tests/cli/walking.sh. Two free-running phases stand in for the observation (12.5 rad/s) and
# the CoP (11 rad/s).
import "../../scenes/style_phase_pg.sps"

oscillator src = phase { omega = 12.5 rad/s; initial = 1 rad }
oscillator env = phase { omega = 11 rad/s; initial = 2 rad }

# adapt = 0 is the built-in Eq. 6 oscillator with the same inputs.
oscillator eq6 = phase {
  omega = 11.31 rad/s
  input src.phase gain 30 /s offset 0.3 rad
  input env.phase gain 40 /s offset 0.1 rad
}
oscillator c0 = style_phase_pg { omega0 = 11.31 rad/s; k_h = 30 /s; k_r = 40 /s; t_on = -1 s
                                 offset = 0.3 rad; cop_offset = 0.1 rad; observed = src.phase; cop = env.phase }
# Locked to the observation alone (k_r = 0): Eq. 6 keeps the offset asin((12.5 - 11.31) / 30);
# with adapt = 0.5 /s the offset decays (time constant about 2 s) and omega reaches 12.5 rad/s.
oscillator l6 = style_phase_pg { omega0 = 11.31 rad/s; k_h = 30 /s; t_on = -1 s; offset = 0.3 rad
                                 observed = src.phase; cop = env.phase }
oscillator la = style_phase_pg { omega0 = 11.31 rad/s; k_h = 30 /s; adapt = 0.5 /s; t_on = -1 s; offset = 0.3 rad
                                 observed = src.phase; cop = env.phase }

experiment check {
  duration = 30 s
  step = 1 ms
  record_every = 10 ms
  record = [eq6.phase, c0.phase, l6.phase, la.phase, la.omega]
  metric same = max(abs(wrap(eq6.phase - c0.phase)))
  metric offset_eq6 = mean(wrap(src.phase - l6.phase - 0.3)) from 20 s
  metric offset_adapt = max(abs(wrap(src.phase - la.phase - 0.3))) from 25 s
  metric omega_adapt = final(la.omega)
}
