# The brachistochrone for a family of end points x = xf, each member started from the solution
# of the one before: tf*(xf) = sqrt(pi xf / g).
#   dcol solve data/problems/examples/brachistochrone_sweep.yaml -j 2
name: brachistochrone_sweep
model:
  builtin: brachistochrone
  parameters: {g: 1}
grid: {scheme: hermite-simpson, intervals: 30}
solver: {tolerance: 1e-10}
sweep:
  argument: xf
  values: [0.5, 1, 1.5, 2]
  warm_start: neighbour
