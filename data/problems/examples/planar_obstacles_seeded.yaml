# The planar obstacle problem (a double integrator around three circles in minimum time) started
# from the pseudo-return seeder rather than a straight line through the obstacles.
#   dcol seed data/problems/examples/planar_obstacles_seeded.yaml   # the seed alone
name: planar_obstacles_seeded
model: planar_obstacles_example
seed: true
grid: {scheme: hermite-simpson, intervals: 40}
