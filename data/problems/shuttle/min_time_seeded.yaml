# The shuttle-arm-satellite manoeuvre in minimum time (specs/shuttle_arm.md), q3(0) = 1.9 rad, the
# bay-wall constraint on, started from the model's seeder: a rest-to-rest joint-space motion
# within the torque bounds, whose motion time is the final time's guess. The seed ignores the
# wall; the solver mends it. Ipopt starts with the seeder's options (mu_init 1e-4,
# bound_push 1e-6) unless solver.ipopt sets them.
name: shuttle_min_time_seeded
description: shuttle arm, minimum time, q3(0) = 1.9, bay wall on, from the seeder
model:
  builtin: shuttle_min_time
  parameters: {q3_initial: 1.9, wall: 1, final_time_min: 10, final_time_max: 300}
seed: true
grid: {scheme: hermite-simpson, intervals: 23}
refinement: {tolerance: 1e-4, max_rounds: 3}
