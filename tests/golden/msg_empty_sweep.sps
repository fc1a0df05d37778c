# An empty sweep list says so (it printed the sweep syntax).
param k = 1 /s
experiment e { sweep k in [] /s }
