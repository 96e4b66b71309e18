# The minimum-energy double integrator with the built-in model: x'' = u from (0, 0) to (1, 0) in
# tf = 1, minimising 1/2 int u^2. J* = 6 with u = 6 - 12 t, which Hermite-Simpson represents
# exactly.
name: double_integrator_min_energy
model: {builtin: double_integrator_min_energy}
grid: {scheme: hermite-simpson, intervals: 16}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
