import "cycle_a.sps"
