# Contact signals exist with the spring-damper ground, on bodies and links with contact points.
body b {
  link l { shape = sphere(0.1 m); mass = 1 kg; point p = [0, 0, 0.1] m }
}
estimator cop = cop_phase { signal = b.cop[0] }
experiment e { record = [b.l.fz, b.p.force, b.support.area] }
