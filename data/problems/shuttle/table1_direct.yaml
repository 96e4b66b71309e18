# The paper's Table 1 by the direct route: minimum energy at tf = 100 s for the family of elbow
# angles q3(0), the bay-wall constraint on, separated Hermite-Simpson on 23 intervals (24 grid
# points). The first member starts from the linear guess with the wall on, the second from the
# first's solution, every later one from the secant through the two before it (values and
# multipliers extrapolated in q3(0)). It ends on a branch of optima 28 to 33 % above table1.yaml's.
#   dcol solve data/problems/shuttle/table1_direct.yaml
# writes results/shuttle_table1_direct/member_K_VALUE/ and summary.csv, summary.json.
name: shuttle_table1_direct
description: shuttle arm, minimum energy at tf = 100 s over q3(0), bay wall on (Table 1)
model:
  builtin: shuttle_min_energy
  parameters: {final_time: 100, wall: 1}
grid: {scheme: hermite-simpson, intervals: 23}
sweep:
  argument: q3_initial
  values: [2.205, 2.204, 2.202, 2.150, 2.100, 2.050, 2.000, 1.950, 1.930, 1.925, 1.900]
  warm_start: secant
