# The shuttle-arm-satellite manoeuvre in minimum time (specs/shuttle_arm.md), q3(0) = 1.9 rad, the
# bay-wall constraint on, reached from nothing better than the linear guess by the paper's route:
#   energy: minimum energy at the fixed tf = 100 s from the linear guess;
#   time:   minimum time from the energy solution (its values only: the costates of a minimum-
#           energy problem mislead a minimum-time one), with grid refinement.
# The stages inherit the top-level keys (model, grid, solver) and replace those they give.
name: shuttle_min_time_paper_route
description: shuttle arm, minimum time, q3(0) = 1.9, bay wall on, via minimum energy
model:
  builtin: shuttle_min_time
  parameters: {q3_initial: 1.9, wall: 1, final_time: 100, final_time_min: 10, final_time_max: 300}
grid: {scheme: hermite-simpson, intervals: 23}
continuation:
  - name: energy
    model:
      builtin: shuttle_min_energy
      parameters: {q3_initial: 1.9, wall: 1, final_time: 100}
  - name: time
    warm_start_multipliers: false
    refinement: {tolerance: 1e-4, max_rounds: 3}
