import "inc/cycle_a.sps"
