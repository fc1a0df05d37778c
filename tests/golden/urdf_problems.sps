# A URDF body whose file has a joint friction, a non-diagonal inertia, an unsupported joint
# type and a link without an inertial: each is reported at its URDF line with this line.
body leg = urdf("urdf_problems.urdf") { fixed_base = true }
