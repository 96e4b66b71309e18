# Bryson-Denham by continuation on its state bound x <= l: first with l = 0.2 (the bound does not
# touch the unconstrained optimum, J = 2) on a trapezoidal grid, then the bound tightened to
# l = 1/9 from that solution, with grid refinement. J* = 4 / (9 l) = 4.
name: bryson_denham_continuation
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
grid: {scheme: hermite-simpson, intervals: 20}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
continuation:
  - name: loose
    constants: {l: 0.2}
    grid: {scheme: trapezoidal}
  - name: tight
    refinement: {tolerance: 1e-6, max_rounds: 4}
