# A URDF body whose file has a joint friction, an inertia violating the triangle inequality,
# an unsupported joint type, a link without mass on a moving joint and a missing mesh: all
# are reported in one pass, each at its URDF line with this line.
body leg = urdf("urdf_problems.urdf") { fixed_base = true }
