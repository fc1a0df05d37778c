# Every kind of token the grammar knows, for tests/editors/highlight.expected.
import "bodies/humanoid22.sps"
param stiffness = 30 kN/m      # a unit after a number
param g = [0, 0, -9.81] m/s^2
param rate = 20 /s * (1 - exp(-t / 2 s))
template arm(mass = 2 kg) { link upper { mass = 0.6 * mass; joint = revolute { axis = [0, 1, 0] } } }
for (side, s) in [(l, 1), (r, -1)] { coupling cuff_{side} { a = robot.{side}_hip; kp = 1.5e2 N*s/m } }
oscillator p = phase { omega = 2 * pi * 0.8 Hz; input q.phase gain k = 1 offset 0.5 }
experiment e { duration = 2 s; model = walk; stop_when = robot.base.height < 0.5 m && !(t >= 3 s) || t != 1; label = "a \"q\"" }
