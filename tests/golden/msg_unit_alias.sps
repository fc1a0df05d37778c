# A unit spelt as in other tools gets the unit meant and the list of units.
param w = 4 rad/sec
param d = 3 seconds
param f = 2 hz
