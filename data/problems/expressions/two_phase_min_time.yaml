# The two-phase minimum-time double integrator written with expressions (the built-in model is
# data/problems/two_phase_min_time.yaml). The phases are linked by state and time continuity, the
# default. t1* = 1, tf* = 2.
name: two_phase_min_time_expressions
phases:
  - name: accelerate
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    time:
      initial: 0
      final: {lower: 0.05, upper: 5, guess: 0.7}
    bounds:
      controls: {u: [0, 1]}
      initial: {x: 0, v: 0}
  - name: brake
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    objective: {mayer: tf}
    time:
      initial: {lower: 0.05, upper: 5, guess: 0.7}
      final: {lower: 0.1, upper: 10, guess: 1.6}
    bounds:
      controls: {u: [-1, 0]}
      final: {x: 1, v: 0}
grid: {scheme: hermite-simpson-compressed, intervals: 10}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
