# A vector element that names no parameter is reported at the element, not as "a list".
param low = 1 Hz
body p { link base { shape = sphere(0.1 m); mass = 1 kg } }
estimator cop = cop_phase { signal = p.cop[1]; bands = [low, hihg] }
