# Bryson-Denham with the built-in model: x'' = u, x(0) = 0, v(0) = 1, x(1) = 0, v(1) = -1, the
# state bound x <= l, minimising 1/2 int u^2. For l <= 1/6, J* = 4 / (9 l): 4 for l = 1/9, the
# bound active on [3 l, 1 - 3 l].
name: bryson_denham
model:
  builtin: bryson_denham
  parameters: {l: 1/9}
grid: {scheme: hermite-simpson, intervals: 30}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
