# The shuttle-arm-satellite model: every number of specs/shuttle_arm.md, read by
# dcol::models::load_shuttle_arm_parameters (include/dcol/models/shuttle_arm.hpp), whose defaults
# equal this file.
#
# Units: kg, m, s, rad, N m. Vectors are in the shuttle body frame S: origin at the shuttle's
# centre of gravity, e1 lateral (toward the bay wall), e2 toward the nose, e3 up out of the bay.
# Sources: "paper" = Glocker, Vogel, von Stryk, "Trajectory Optimization of a Shuttle Mounted
# Robot"; "recon" = the spec's reconstruction of what the paper leaves open (reason given).

shuttle:
  mass: 104325                # paper
  size: [8.0, 37.19, 6.5]     # paper (solid cuboid edges); recon: assigned to e1, e2, e3

links:                        # solid cylinders: axial inertia m r^2/2, transverse m(3r^2+l^2)/12
  - mass: 18.9                # paper, link 1
    length: 0.6               # paper
    radius: 0.2               # paper
    direction: [0, 0, 1]      # recon: runs along +e3 from the mount point
  - mass: 200                 # paper, link 2
    length: 7.12              # paper
    radius: 0.2               # paper
    direction: [0, 1, 0]      # recon: along +e2 in the zero configuration
  - mass: 200                 # paper, link 3
    length: 7.12              # paper
    radius: 0.2               # paper
    direction: [0, 1, 0]      # recon: along +e2 in the zero configuration

satellite:                    # solid sphere, inertia 2/5 m r^2, rigidly fixed to link 3
  mass: 2500                  # paper
  radius: 2.0                 # paper (also the r of the wall distance)
  offset: 2.0                 # recon: centre on link 3's axis, 2 m beyond its end (touches the tip)

joints:
  mount_point: [0.71, 4.23, 0.30]  # recon: direction chosen so that Table 1's first rows start touching the wall
  mount_distance: 4.30             # paper: "about 4.3 m" from the shuttle's centre of gravity
  axes:                            # recon, zero configuration
    - [0, 0, -1]                   # joint 1, shoulder yaw, at the mount point
    - [1, 0, 0]                    # joint 2, shoulder pitch, at the end of link 1: +q2 raises link 2 toward +e3
    - [-1, 0, 0]                   # joint 3, elbow pitch, at the end of link 2: +q3 bends link 3 down
  lower: [-1.6, -0.1, 0.3]         # recon: joint limits, active in the optimal manoeuvres
  upper: [1.6, 1.6, 2.8]           # recon

torque_bound: 725             # recon: |u_i| <= 725 for all joints, calibrated to the paper's 83.77 s minimum time

wall:                         # paper: W = {x1_min < x1 < x1_max, x3 < x3_max} in S; constraint Delta(W, p_cs) >= margin
  x1_min: 2.3                 # paper
  x1_max: 2.5                 # paper
  x3_max: 0.3                 # paper
  safety_margin: 0.0          # paper: default 0, may be added to r

boundary:
  q_initial: [0.9, 0.4683, 1.9]      # paper (q3(0) varies in Table 1's family)
  q_final: [0.0, 0.994, 1.153]       # paper
  phi_initial: [0, 0, 0]             # paper
  phi_final: [0, 0, 0]               # paper
  rates_initial: [0, 0, 0, 0, 0, 0]  # paper: (phi_dot, q_dot) at rest at t = 0
  rates_final: [0, 0, 0, 0, 0, 0]    # paper: at rest at t_f

problems:
  min_energy_final_time: 100.0                 # paper: t_f of the minimum-energy problem, s
  table1_q3_initial: [2.205, 2.204, 2.202, 2.150, 2.100, 2.050, 2.000, 1.950, 1.930, 1.925, 1.900]  # paper
  table1_grid_points: 24                       # paper: grid of Table 1's solves
  table1_cpu_time: 826                         # paper: s for all 11 (DIRCOL 2.1 + SNOPT, 150 MHz MIPS R4400)
  table1_wall_distance: [0.007, 0.03]          # recon: Delta at t = 0 for q3(0) = 2.205, 2.204, 2.202, m
  min_time_paper: 83.77                        # paper: minimum time, s
  min_time_grid_points: 54                     # paper: refined grid of the minimum-time solve
  min_time_wall_active: [36, 59]               # paper: wall constraint active over about this interval, s
  min_time_reconstruction: 83.8                # recon: minimum time of this model by an independent implementation, s
  small_torque_bound: 200                      # recon: with this bound min time > 100 s and min energy at 100 s is infeasible
