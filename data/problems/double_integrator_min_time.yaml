# The minimum-time double integrator with the built-in model: x'' = u, |u| <= 1, from (0, 0) to
# (1, 0) at rest. tf* = 2, bang-bang control +1 then -1, switching at t = 1 (a node of the even
# grid, where separated Hermite-Simpson's quadratic controls represent the switch exactly).
name: double_integrator_min_time
model: double_integrator_min_time
grid: {scheme: hermite-simpson, intervals: 20}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
