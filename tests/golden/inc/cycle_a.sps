import "cycle_b.sps"
