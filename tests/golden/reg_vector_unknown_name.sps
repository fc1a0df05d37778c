# A vector element that names no parameter is reported at the element, not as "a list".
param low = 1 Hz
ground { model = spring_damper }; body p { link base { shape = sphere(0.1 m); mass = 1 kg; contact c = [0, 0, -0.1] m } }
estimator cop = cop_phase { signal = p.cop[1]; bands = [low, hihg] }
