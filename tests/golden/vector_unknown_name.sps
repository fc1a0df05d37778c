# A vector element that names no parameter is reported at the element, not as "a list".
param omega_robot = 11 rad/s
oscillator net = kuramoto { omega = [omega_robot, omega_fats]; K = [[0, 1], [1, 0]] /s }
