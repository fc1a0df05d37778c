# The robot side of the imitation experiments of Sec. 4.3, shared by every observation:
# robot, ground, pattern model, CoP phase, the adaptive pattern generator (phase pg, style
# pg_style, pattern pg_out), the sinusoidal starter, the hand-over and the PD servo. The
# importing file declares the gains k_h, k_r, k_w (and omega_fast) as `param`, the pattern
# model `walk` (the pattern generator's joint targets), and an estimator named `user_motion`
# (outputs phase and style, in the model's coordinates) that observes the walker being imitated:
#   imitation_setup.sps           the in-model observation (the learned model's own output)
#   imitation_recorded_setup.sps  recorded test walks replayed on a fixed-base human (Fig. 2b)
#   imitation_human_setup.sps     a human walking beside the robot, its angles measured
import "bodies/humanoid22.sps"
import "style_phase_pg.sps"

param cop_offset = 0 rad
param omega_robot = 11.31 rad/s       # the pattern generator's own speed: walk.sps's measured gait (0.556 s cycle)
param omega_slow = 11.0 rad/s         # its third style (from 37.5 s)
# The learned model's phase origin relative to the walker's oscillator phase (alignment puts
# phase 0 where the first training sequence starts): model phase = pg.phase + this.
# Measured by scenes/measure_phase_offset.sps (atan2 of its off_sin, off_cos metrics).
param model_phase_offset = -0.771 rad

world { gravity = [0, 0, -9.81] m/s^2 }
ground {
  model = spring_damper
  kp_z = 30000 N/m;  kd_z = 1000 N*s/m
  kd_x = 2500 N*s/m; kd_y = 2500 N*s/m
}
param drop = 0 m                       # initial height of the soles above the ground (initial condition)
body robot = humanoid22(mass = 60 kg, height = 1.58 m) { position = [0, 0, 0.8374 m + drop] }

estimator cop = cop_phase { signal = robot.cop_heading[1]; omega = omega_robot; cutoff = 8 Hz }

# The pattern generator's phase pg: Eq. 6, dphi/dt = omega + k_h sin(phi_h - phi - offset)
# + k_r sin(phi_cop - phi - cop_offset), with k_h on after the hand-over (15 s). With
# adapt_omega > 0 (our extension, not in the paper) the observation term also moves the natural
# frequency, d omega / dt = adapt_omega * k_h sin(phi_h - phi - offset), as in an
# adaptive-frequency oscillator: Eq. 6's locked offset against a faster or slower observed
# style, asin((omega_h - omega - CoP term) / k_h), then decays with time constant about
# 1 / adapt_omega. adapt_omega = 0 is Eq. 6 as printed (the paper's experiments).
param adapt_omega = 0 /s
oscillator pg = style_phase_pg {
  omega0 = omega_robot; k_h = k_h; k_r = k_r; adapt = adapt_omega; t_on = 15 s   # on after the hand-over
  offset = model_phase_offset; cop_offset = cop_offset
  observed = user_motion.phase; cop = cop.phase
}
style pg_style { model = walk; input user_motion.style gain k_w = k_w }   # Eq. 7

controller pg_out = pattern { model = walk; phase = pg.phase; style = pg_style.w
                              phase_offset = model_phase_offset }
controller starter = sine_walker {
  body = robot; phase = pg.phase
  # the working gait of walk.sps, ramped in faster: sway from 1 s, steps from 4 s, stride from 8 s
  roll_amplitude = 3 deg; lift_amplitude = 4 deg; step_amplitude = 2 deg; lift_offset = 3.14159 rad
  hip_pitch_bias = -10 deg; knee_bias = 20 deg; ankle_pitch_bias = -10 deg; lean = 1.5 deg
  hip_roll_bias = 4 deg
  sway_start = 1 s; step_start = 4 s; walk_start = 8 s
}
controller handover = signal_blend { a = starter.y; b = pg_out.y; size = 22; start = 12 s; ramp = 3 s }
controller robot_pd = pd { body = robot; joints = all; target = handover.y
                           kp = 2000 N*m/rad; kd = 100 N*m*s/rad }

