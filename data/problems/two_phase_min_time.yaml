# The minimum-time double integrator in two phases with the built-in model: u in [0, 1] while
# accelerating, [-1, 0] while braking, the switching time free. t1* = 1, tf* = 2. Compressed
# Hermite-Simpson (linear controls) finds both exactly; see docs/problem_files.md on schemes.
name: two_phase_min_time
model: two_phase_min_time
grid: {scheme: hermite-simpson-compressed, intervals: 10}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
