# The brachistochrone written with expressions; the same problem as the built-in model
# (data/problems/brachistochrone.yaml), bound for bound and guess for guess, so both reach the
# same discrete optimum. y points down; the optimum is the cycloid with tf* = sqrt(pi xf / g).
name: brachistochrone_expressions
constants:
  xf: 1
  g: 1
  tstar: sqrt(pi*xf/g)   # the optimal time, for the time bounds and guess
phases:
  - name: slide
    states: [x, y, v]
    controls: [theta]
    definitions:
      - s: sin(theta)
    dynamics:
      x: v*cos(theta)
      y: v*s
      v: g*s
    objective:
      mayer: tf
    time:
      initial: 0
      final: {lower: 0.01, upper: 10*tstar, guess: 1.2*tstar}
    bounds:
      states: {v: [0, inf]}
      controls: {theta: [-pi/2, pi]}
      initial: {x: 0, y: 0, v: 0}
      final: {x: xf}
guess:
  phases:
    slide:
      time: [0, 1.2*tstar]
      states: {x: [0, xf], y: [0, xf/2], v: [0, sqrt(g*xf)]}
      controls: {theta: 0.5}
grid: {scheme: hermite-simpson, intervals: 40}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
