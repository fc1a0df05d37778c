# One wrong unit in a sweep list is one error, not one per value.
oscillator o = phase { omega = 1 rad/s; input o.phase gain k = 1 /s }
experiment e { sweep o.k in [1 m, 2 m, 3 m] }
