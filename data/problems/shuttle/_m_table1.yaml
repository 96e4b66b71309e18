# The paper's Table 1: minimum energy at tf = 100 s for the family of elbow angles q3(0), the
# bay-wall constraint on, separated Hermite-Simpson on 23 intervals (24 grid points).
# The first member by continuation from the linear guess: minimum energy without the wall, then
# with it. Every later member starts at the wall stage: the second from the first's solution, the
# others from the secant through the two members before (values and multipliers extrapolated in
# q3(0)). This reaches optima 22 to 25 % lower than the direct route (table1_direct.yaml: the wall
# on from the linear guess), in fewer iterations.
#   dcol solve data/problems/shuttle/table1.yaml
# writes results/shuttle_table1/member_K_VALUE/ and summary.csv, summary.json.
name: shuttle_table1
description: shuttle arm, minimum energy at tf = 100 s over q3(0), bay wall on (Table 1)
model:
  builtin: shuttle_min_energy
  parameters: {final_time: 100, wall: 1}
grid: {scheme: hermite-simpson, intervals: 23}
continuation:
  - name: free-space
    model:
      builtin: shuttle_min_energy
      parameters: {final_time: 100, wall: 0}
    # The linear guess is far from feasible (its rates are zero while its angles move): start
    # with Ipopt's feasibility restoration instead of spending iterations on rejected steps.
    solver: {ipopt: {start_with_resto: yes}}
  - name: wall
    # From the free-space optimum the wall is violated; a larger initial barrier than the warm
    # default (1e-6) lets the first steps move away from the bounds. Warm members start this
    # stage at a neighbour with the sweep's neighbour options instead.
    solver: {ipopt: {mu_init: 1e-3}}
sweep:
  argument: q3_initial
  values: [2.205, 2.204, 2.202, 2.150, 2.100, 2.050, 2.000, 1.950, 1.930, 1.925, 1.900]
  warm_start: secant
  from_stage: wall
solver: {linear_solver: mumps}
