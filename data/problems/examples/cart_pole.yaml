# Cart-pole swing-up (M. Kelly, "An introduction to trajectory optimization", SIAM Review 2017,
# section 6 and appendix E): a cart of mass m1 on a rail carries a pole of mass m2 at distance l
# from the pivot; the force u on the cart swings the pole from hanging down (q = 0) to upright
# (q = pi) while the cart moves by d, in the fixed time T, minimising int u^2.
# Written from README.md and docs/problem_files.md alone, as a check that they suffice.
name: cart_pole
description: cart-pole swing-up, minimum force squared, fixed final time
constants:
  m1: 1.0      # cart mass, kg
  m2: 0.3      # pole mass, kg
  l: 0.5       # pole length, m
  g: 9.81      # gravity, m/s^2
  d: 1.0       # final cart position, m
  dmax: 2.0    # rail half-length, m
  umax: 20.0   # force limit, N
  T: 2.0       # duration, s
phases:
  - name: swing
    states: [pos, q, vel, omega]
    controls: [u]
    definitions:
      - s: sin(q)
      - c: cos(q)
      - den: m1 + m2*(1 - c^2)
    dynamics:
      pos: vel
      q: omega
      vel: (l*m2*s*omega^2 + u + m2*g*c*s) / den
      omega: -(l*m2*c*s*omega^2 + u*c + (m1 + m2)*g*s) / (l*den)
    objective:
      lagrange: u^2
    time: {initial: 0, final: T}
    bounds:
      states: {pos: [-dmax, dmax]}
      controls: {u: [-umax, umax]}
      initial: {pos: 0, q: 0, vel: 0, omega: 0}
      final: {pos: d, q: pi, vel: 0, omega: 0}
guess:
  phases:
    swing:
      time: [0, T]
      states: {pos: [0, d], q: [0, pi], vel: 0, omega: 0}
      controls: {u: 0}
grid: {scheme: hermite-simpson, intervals: 40}
solver: {tolerance: 1e-9, constraint_tolerance: 1e-9}
output: {plots: [states, controls]}
