# The shuttle-arm-satellite manoeuvre at minimum energy (specs/shuttle_arm.md): the arm moves the
# satellite from q(0) (with q3(0) = 1.9 rad) to q(tf) in the fixed time tf = 100 s minimising
# int u^T u dt, the shuttle's attitude restored at the end, the bay-wall constraint on.
# Separated Hermite-Simpson on 23 intervals: 24 grid points, as in the paper's Table 1.
name: shuttle_min_energy
description: shuttle arm, minimum energy, tf = 100 s, q3(0) = 1.9, bay wall on
model:
  builtin: shuttle_min_energy
  parameters: {q3_initial: 1.9, final_time: 100, wall: 1}
grid: {scheme: hermite-simpson, intervals: 23}
