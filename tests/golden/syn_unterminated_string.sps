import "bodies/humanoid.sps
