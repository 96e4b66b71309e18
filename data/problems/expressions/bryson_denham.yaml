# Bryson-Denham written with expressions (the built-in model is data/problems/bryson_denham.yaml).
# J* = 4 / (9 l) = 4 for l = 1/9.
name: bryson_denham_expressions
constants: {l: 1/9}
phases:
  - name: motion
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    objective: {lagrange: 0.5*u^2}
    time: {initial: 0, final: 1}
    bounds:
      states: {x: [-inf, l]}
      initial: {x: 0, v: 1}
      final: {x: 0, v: -1}
grid: {scheme: hermite-simpson, intervals: 30}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
