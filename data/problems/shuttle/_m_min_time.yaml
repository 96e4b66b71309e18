# The shuttle-arm-satellite manoeuvre in minimum time (specs/shuttle_arm.md), q3(0) = 1.9 rad, the
# bay-wall constraint on, from nothing better than the linear guess. The route, by continuation:
#   energy, free space: minimum energy at tf = 100 s without the wall (an easy problem);
#   time, free space:   minimum time without the wall (about 70.6 s);
#   time:               minimum time with the wall, from the free-space solution's values (the
#                       satellite is lifted over the wall by the solver), then grid refinement.
# It reaches the reconstruction's optimum near 83.8 s. The paper's route (min_time_paper_route.yaml:
# energy at 100 s with the wall, then time) converges to another local optimum near 87.9 s.
# The stages inherit the top-level keys (model, grid, solver) and replace those they give.
name: shuttle_min_time
description: shuttle arm, minimum time, q3(0) = 1.9, bay wall on
model:
  builtin: shuttle_min_time
  parameters: {q3_initial: 1.9, wall: 1, final_time: 90, final_time_min: 10, final_time_max: 300}
grid: {scheme: hermite-simpson, intervals: 23}
continuation:
  - name: energy-free-space
    model:
      builtin: shuttle_min_energy
      parameters: {q3_initial: 1.9, wall: 0, final_time: 100}
  - name: time-free-space
    warm_start_multipliers: false
    model:
      builtin: shuttle_min_time
      parameters: {wall: 0}
  - name: time
    warm_start_multipliers: false
    refinement: {tolerance: 1e-3, max_rounds: 3, max_insert: 3}
    # The refined rounds start from the coarser round's solution mapped onto the finer mesh, with
    # controls on their bounds; kept 1e-4 inside them (the warm default is 1e-9) the first steps
    # are not cut short: 67 and 58 iterations instead of 81 and 72. Round 0 starts cold.
    solver:
      ipopt: {warm_start_bound_push: 1e-4, warm_start_slack_bound_push: 1e-4,
              warm_start_mult_bound_push: 1e-4}
solver: {linear_solver: mumps}
