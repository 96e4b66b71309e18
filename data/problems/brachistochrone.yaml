# The brachistochrone with the built-in model: the fastest slide from rest at the origin to
# x = xf under gravity g (y downward). The optimum is the cycloid with tf* = pi sqrt(xf / (pi g)):
# 1.772453850905516 for xf = 1, g = 1.
name: brachistochrone
model:
  builtin: brachistochrone
  parameters: {xf: 1, g: 1}
grid: {scheme: hermite-simpson, intervals: 40}
solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}
