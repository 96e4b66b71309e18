# The minimum-time double integrator written with expressions (the built-in model is
# data/problems/double_integrator_min_time.yaml). tf* = 2.
name: double_integrator_min_time_expressions
phases:
  - name: motion
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    objective: {mayer: tf}
    time:
      initial: 0
      final: {lower: 0.1, upper: 10, guess: 1.5}
    bounds:
      controls: {u: [-1, 1]}
      initial: {x: 0, v: 0}
      final: {x: 1, v: 0}
grid: {scheme: hermite-simpson, intervals: 20}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
