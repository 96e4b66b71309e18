# The minimum-energy double integrator written with expressions (the built-in model is
# data/problems/double_integrator_min_energy.yaml). J* = 6.
name: double_integrator_min_energy_expressions
phases:
  - name: motion
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    objective: {lagrange: 0.5*u^2}
    time: {initial: 0, final: 1}
    bounds:
      initial: {x: 0, v: 0}
      final: {x: 1, v: 0}
grid: {scheme: hermite-simpson, intervals: 16}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
