#!/usr/bin/env python3
"""Side-by-side comparison of dcol and CasADi on the shuttle problems (specs/shuttle_arm.md).

The model is stated here from the spec alone, not through dcol: the kinetic energy of the five
bodies (shuttle cuboid, three cylinders, sphere) with the shuttle's position eliminated through the
fixed system centre of mass (zero linear momentum makes the shuttle's translation a cyclic
coordinate with zero momentum, so Routh's reduction is just that substitution). M(phi, q) is the
Hessian of T in the velocities and b follows from Lagrange's equations; joint torques do work
u . q_dot, so they enter as [0; u]. The script checks the model against the spec's closed-form
p_cs(q), against its own physics (M symmetric positive definite, dT/dt = u . q_dot), and against
dcol's dynamics at random states (shuttle_table --dynamics-check).

The transcription is dcol's: separated Hermite-Simpson on 23 uniform intervals, variables node by
node with each midpoint after its node, defects interval by interval (Simpson rows, then
interpolation rows), the wall constraint at every node and then every midpoint, end states as
fixed bounds, dcol's default guess (states linear between the fixed end values, controls 0).
dcol hands Ipopt user scaling; CasADi's Ipopt interface passes no per-variable scaling, so the
NLP is stated in dcol's scaled variables (the factors read from shuttle_table --nlp-dump), which is
what Ipopt sees inside dcol, with Ipopt's own scaling off. The same dump checks the two NLPs value
by value (bounds, guess, f, g, Jacobian, Hessian of the Lagrangian). `--scaling none` states the NLP
in physical units with Ipopt's default gradient-based scaling instead (a first CasADi attempt).

q3(0) enters only the bounds of one variable and the guess, so one NLP serves all eleven members:
one build per solver (cold options, warm-start options, minimum time).

The two Ipopts are not the same build: dcol links the system's (Debian 12: Ipopt 3.11.9, MUMPS
5.5.1), CasADi 3.8.2 bundles Ipopt 3.14.19 with its own MUMPS. With identical NLPs and options the
iterates agree to 1e-6 for the first iterations ("same path for" counts them) and part ways once
rounding gets amplified, typically at the first restoration phase; on these non-convex problems
the runs can then end in different local optima. Where they do, CasADi is restarted from dcol's
final primal-dual point: if it accepts it within an iteration or two, dcol's result is a KKT point
of this NLP too, and the difference is one of local optima, not of the problems.

Usage: bench/peers/casadi_shuttle.py [--build build] [--form sx|map] [--scaling dcol|none]
                                     [--skip-dcol FILE] [--checks 20]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
VENV = os.path.join(HERE, ".venv")
CASADI = "casadi==3.8.2"


def ensure_venv():
    """Re-runs this script inside bench/peers/.venv, creating it on first use."""
    if os.environ.get("DCOL_PEERS_INSIDE") == "1":
        return
    python = os.path.join(VENV, "bin", "python")
    if not os.path.exists(python):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
        subprocess.check_call([python, "-m", "pip", "install", "-q", CASADI])
    os.execve(python, [python] + sys.argv, dict(os.environ, DCOL_PEERS_INSIDE="1"))


# ---------------------------------------------------------------------------------------------
# The spec's numbers (specs/shuttle_arm.md), restated so that nothing here depends on dcol.

SHUTTLE_MASS = 104325.0
SHUTTLE_SIZE = (8.0, 37.19, 6.5)  # along e1, e2, e3
# (mass, length, radius, direction in the zero configuration)
LINKS = [(18.9, 0.6, 0.2, (0.0, 0.0, 1.0)),
         (200.0, 7.12, 0.2, (0.0, 1.0, 0.0)),
         (200.0, 7.12, 0.2, (0.0, 1.0, 0.0))]
JOINT_AXES = [(0.0, 0.0, -1.0), (1.0, 0.0, 0.0), (-1.0, 0.0, 0.0)]  # zero configuration
MOUNT = (0.71, 4.23, 0.30)
SAT_MASS, SAT_RADIUS, SAT_OFFSET = 2500.0, 2.0, 2.0
U_MAX = 725.0
Q_LO, Q_HI = (-1.6, -0.1, 0.3), (1.6, 1.6, 2.8)
Q0, QF = (0.9, 0.4683, 1.9), (0.0, 0.994, 1.153)
WALL_X1, WALL_X3 = (2.3, 2.5), 0.3
TABLE1_Q3 = [2.205, 2.204, 2.202, 2.150, 2.100, 2.050, 2.000, 1.950, 1.930, 1.925, 1.900]
TF_ENERGY, TF_MIN, TF_MAX = 100.0, 10.0, 300.0
INTERVALS = 23
NX, NU = 12, 3
INF = float("inf")


def rotation(ca, axis, angle):
    """Rodrigues' formula for a unit axis."""
    x, y, z = axis
    k = ca.SX([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return ca.SX.eye(3) + ca.sin(angle) * k + (1 - ca.cos(angle)) * (k @ k)


def cylinder_inertia(ca, m, l, r, axis):
    """Solid cylinder about its CoM, in the link's own frame (its axis along `axis`)."""
    a = m * r * r / 2
    t = m * (3 * r * r + l * l) / 12
    d = [t, t, t]
    d[[abs(c) for c in axis].index(1.0)] = a
    return ca.diag(ca.DM(d))


def chain(ca, q):
    """Per body: (mass, inertia in its frame, CoM in S, rotation S <- body), and p_cs.

    Each joint sits at the end of the link before it (joint 1 at the mount point), its axis and its
    link's direction fixed in the inner body's frame as they are in the zero configuration."""
    a, b, c = SHUTTLE_SIZE
    ms = SHUTTLE_MASS
    bodies = [(ms, ca.diag(ca.DM([ms / 12 * (b * b + c * c), ms / 12 * (a * a + c * c),
                                  ms / 12 * (a * a + b * b)])), ca.SX.zeros(3), ca.SX.eye(3))]
    joint = ca.SX(ca.DM(MOUNT))
    rot = ca.SX.eye(3)
    for i, (m, l, r, d) in enumerate(LINKS):
        rot = rot @ rotation(ca, JOINT_AXES[i], q[i])
        direction = rot @ ca.DM(d)
        bodies.append((m, cylinder_inertia(ca, m, l, r, d), joint + l / 2 * direction, rot))
        tip = joint + l * direction
        if i == 2:  # the satellite: on link 3's axis, its surface touching the link tip
            centre = tip + SAT_OFFSET * direction
            bodies.append((SAT_MASS, ca.DM.eye(3) * (0.4 * SAT_MASS * SAT_RADIUS ** 2), centre, rot))
        joint = tip
    return bodies, centre


def closed_form_pcs(q):
    """The spec's closed form of the satellite centre (plain floats), an independent check."""
    h = (math.sin(q[0]), math.cos(q[0]), 0.0)
    d2 = [math.cos(q[1]) * h[i] + (math.sin(q[1]) if i == 2 else 0.0) for i in range(3)]
    s = q[1] - q[2]
    d3 = [math.cos(s) * h[i] + (math.sin(s) if i == 2 else 0.0) for i in range(3)]
    return [MOUNT[i] + (0.6 if i == 2 else 0.0) + 7.12 * d2[i] + 9.12 * d3[i] for i in range(3)]


def wall_distance(ca, p):
    """Delta(W, p) of the spec: the sphere's signed distance to the slab W, which is unbounded
    along e2 and downward, so only x1 and x3 matter."""
    x1, x3 = p[0], p[2]
    dx = ca.fmax(ca.fmax(WALL_X1[0] - x1, x1 - WALL_X1[1]), 0)
    dz = ca.fmax(x3 - WALL_X3, 0)
    both = ca.logic_and(dx > 0, dz > 0)
    # The inner if_else keeps sqrt's derivative finite where it is not used (CasADi evaluates
    # both branches, and 0 * inf would poison the Hessian).
    outside = ca.if_else(both, ca.sqrt(ca.if_else(both, dx * dx + dz * dz, 1)), dx + dz)
    depth = ca.fmin(ca.fmin(x1 - WALL_X1[0], WALL_X1[1] - x1), WALL_X3 - x3)
    inside = ca.logic_and(dx <= 0, dz <= 0)
    return ca.if_else(inside, -depth, outside) - SAT_RADIUS


def model(ca):
    """Functions of the free-floating model: f(x, u), M(x), b(x), p_cs(q), Delta(q)."""
    phi, q = ca.SX.sym("phi", 3), ca.SX.sym("q", 3)
    dphi, dq = ca.SX.sym("dphi", 3), ca.SX.sym("dq", 3)
    u = ca.SX.sym("u", 3)
    th, dth = ca.vertcat(phi, q), ca.vertcat(dphi, dq)
    r_is = (rotation(ca, (1, 0, 0), phi[0]) @ rotation(ca, (0, 1, 0), phi[1])
            @ rotation(ca, (0, 0, 1), phi[2]))
    bodies, pcs = chain(ca, q)
    total = sum(m for m, _, _, _ in bodies)
    com = sum((m * p for m, _, p, _ in bodies), ca.SX.zeros(3)) / total
    # Body angular velocity of the shuttle (frame S), from R_IS^T dR_IS/dt.
    w = r_is.T @ ca.reshape(ca.jtimes(ca.vec(r_is), phi, dphi), 3, 3)
    omega_s = ca.vertcat(w[2, 1], w[0, 2], w[1, 0])
    T = 0
    for m, inertia, p, rot in bodies:
        # CoM velocity in the inertial frame, expressed in S (its length is frame-free): the
        # shuttle's rotation carries the offset from the system CoM, which the joints also move.
        # Expressing it in S leaves phi only in omega_s, which keeps the expressions small.
        rho = p - com
        v = ca.cross(omega_s, rho) + ca.jtimes(rho, q, dq)
        # Body angular velocity: the shuttle's, seen from the body, plus the joints' own.
        wr = rot.T @ ca.reshape(ca.jtimes(ca.vec(rot), q, dq), 3, 3)
        omega = rot.T @ omega_s + ca.vertcat(wr[2, 1], wr[0, 2], wr[1, 0])
        T += 0.5 * m * ca.dot(v, v) + 0.5 * ca.dot(omega, inertia @ omega)
    M = ca.hessian(T, dth)[0]
    momentum = ca.gradient(T, dth)
    b = ca.gradient(T, th) - ca.jtimes(momentum, th, dth)
    x = ca.vertcat(th, dth)
    acc = ca.solve(M, b + ca.vertcat(0, 0, 0, u))
    return {
        "f": ca.Function("f", [x, u], [ca.vertcat(dth, acc)]),
        "M": ca.Function("M", [x], [M]),
        "b": ca.Function("b", [x], [b]),
        "T": ca.Function("T", [x], [T]),
        "pcs": ca.Function("pcs", [q], [pcs]),
        "wall": ca.Function("wall", [q], [wall_distance(ca, pcs)]),
    }


# ---------------------------------------------------------------------------------------------
# Checks of the model: against the closed form, against its own physics, against dcol.

def rel(a, b):
    """Normwise relative difference, max |a - b| / max |b|."""
    return max(abs(x - y) for x, y in zip(a, b)) / max(max(abs(y) for y in b), 1e-300)


def check_model(ca, fns, shuttle_table, count):
    import random
    import numpy
    rng = random.Random(7)
    worst_pcs = 0.0
    for _ in range(200):
        qq = [rng.uniform(Q_LO[i], Q_HI[i]) for i in range(3)]
        worst_pcs = max(worst_pcs, rel(list(fns["pcs"](qq).full().ravel()), closed_form_pcs(qq)))
    worst_sym, smallest = 0.0, INF
    for _ in range(50):
        xx = [rng.uniform(-0.5, 0.5) for _ in range(3)] + \
             [rng.uniform(Q_LO[i], Q_HI[i]) for i in range(3)] + [0.0] * 6
        m = fns["M"](xx).full()
        worst_sym = max(worst_sym, abs(m - m.T).max() / abs(m).max())
        smallest = min(smallest, numpy.linalg.eigvalsh(m).min())
    # The work-energy check of the spec: dT/dt = u . q_dot along the dynamics.
    x, u = ca.SX.sym("x", NX), ca.SX.sym("u", NU)
    tdot = ca.jtimes(fns["T"](x), x, fns["f"](x, u))
    power = ca.Function("power", [x, u], [tdot - ca.dot(u, x[9:12])])
    worst_power = 0.0
    for _ in range(50):
        xx = [rng.uniform(-0.5, 0.5) for _ in range(3)] + \
             [rng.uniform(Q_LO[i], Q_HI[i]) for i in range(3)] + \
             [rng.uniform(-0.05, 0.05) for _ in range(3)] + [rng.uniform(-0.5, 0.5) for _ in range(3)]
        uu = [rng.uniform(-U_MAX, U_MAX) for _ in range(3)]
        scale = abs(sum(a * b for a, b in zip(uu, xx[9:12]))) + 1e-12
        worst_power = max(worst_power, abs(float(power(xx, uu))) / scale)
    print("Model checks (CasADi model alone): p_cs vs the spec's closed form, max rel %.1e over "
          "200 joint states; M symmetric to %.1e, smallest eigenvalue %.4g (positive definite); "
          "|dT/dt - u.q_dot| / |u.q_dot| <= %.1e over 50 states." % (
              worst_pcs, worst_sym, smallest, worst_power))

    out = subprocess.check_output([shuttle_table, "--dynamics-check", str(count)], text=True)
    worst = {"dx": 0.0, "acc": 0.0, "M": 0.0, "b": 0.0, "p_cs": 0.0, "wall": 0.0}
    for line in out.splitlines():
        r = json.loads(line)
        x, u = r["x"], r["u"]
        dx = list(fns["f"](x, u).full().ravel())
        worst["dx"] = max(worst["dx"], rel(dx, r["dx"]))
        worst["acc"] = max(worst["acc"], rel(dx[6:], r["dx"][6:]))
        worst["M"] = max(worst["M"], rel(list(fns["M"](x).full().ravel(order="F")), r["M"]))
        worst["b"] = max(worst["b"], rel(list(fns["b"](x).full().ravel()), r["b"]))
        worst["p_cs"] = max(worst["p_cs"], rel(list(fns["pcs"](x[3:6]).full().ravel()), r["p_cs"]))
        worst["wall"] = max(worst["wall"], abs(float(fns["wall"](x[3:6])) - r["wall"]))
    print("Against dcol at %d random states (shuttle_table --dynamics-check), max normwise "
          "relative difference: dx/dt %.1e (accelerations alone %.1e), M %.1e, b %.1e, p_cs %.1e; "
          "wall distance max abs %.1e m." % (count, worst["dx"], worst["acc"], worst["M"],
                                              worst["b"], worst["p_cs"], worst["wall"]))
    print()
    return worst


# ---------------------------------------------------------------------------------------------
# The transcription.

class Transcription:
    """The NLP of one shuttle problem in dcol's layout.

    `scales` (x_scale, g_scale, objective_scale, as dcol hands them to Ipopt; read from
    shuttle_table --nlp-dump so that the two NLPs stay the same when dcol's scaling rules change)
    states it in the scaled variables v = x * x_scale; None states it in physical units."""

    def __init__(self, ca, fns, min_time, form, scales):
        self.min_time, self.scaled = min_time, scales is not None
        n = INTERVALS
        self.nv = (1 if min_time else 0) + (2 * n + 1) * (NX + NU)
        self.typ = [1 / s for s in scales["x_scale"]] if scales else [1.0] * self.nv
        self.objective_scale = scales["objective_scale"] if scales else 1.0
        assert len(self.typ) == self.nv, "dcol's NLP has another layout"
        self.node = [(1 if min_time else 0) + 2 * k * (NX + NU) for k in range(n + 1)]
        self.mid = [self.node[k] + NX + NU for k in range(n)]
        t0 = time.perf_counter()
        sym = ca.SX if form == "sx" else ca.MX
        v = sym.sym("v", self.nv)
        w = v * ca.DM(self.typ)  # physical values
        tf = w[0] if min_time else TF_ENERGY
        h = tf / n
        pts = self.node + self.mid  # nodes, then midpoints: dcol's order of the path rows
        X = ca.horzcat(*[w[p:p + NX] for p in pts])
        U = ca.horzcat(*[w[p + NX:p + NX + NU] for p in pts])
        if form == "sx":
            F = ca.horzcat(*[fns["f"](X[:, j], U[:, j]) for j in range(len(pts))])
            D = ca.horzcat(*[fns["wall"](X[3:6, j]) for j in range(len(pts))])
        else:  # one call of each Function over all points: a small expression graph
            F = fns["f"].map(len(pts))(X, U)
            D = fns["wall"].map(len(pts))(X[3:6, :])
        g = []
        for k in range(n):
            a, b, m = k, k + 1, n + 1 + k  # columns of node k, node k + 1, midpoint k
            g.append(X[:, b] - X[:, a] - h / 6 * (F[:, a] + 4 * F[:, m] + F[:, b]))
            g.append(X[:, m] - (X[:, a] + X[:, b]) / 2 - h / 8 * (F[:, a] - F[:, b]))
        g.append(D.T)
        g = ca.vertcat(*g)
        self.ng = g.shape[0]
        self.ng_defects = 2 * n * NX
        self.g_scale = scales["g_scale"] if scales else [1.0] * self.ng
        assert len(self.g_scale) == self.ng, "dcol's NLP has other constraints"
        g = g * ca.DM(self.g_scale)
        if min_time:
            f = tf
        else:
            L = ca.sum1(U * U)
            f = sum(h / 6 * (L[k] + 4 * L[n + 1 + k] + L[k + 1]) for k in range(n))
        self.nlp = {"x": v, "f": f * self.objective_scale, "g": g}
        self.expr_s = time.perf_counter() - t0

    def objective_unscaled(self, f):
        return f / self.objective_scale

    def bounds(self, q3):
        """Variable bounds (in the NLP's variables) for initial elbow angle q3."""
        lo, hi = [], []
        if self.min_time:
            lo.append(TF_MIN)
            hi.append(TF_MAX)
        x0, xf = self.end_states(q3)
        for k in range(INTERVALS + 1):
            for point in ([k] if k == INTERVALS else [k, -1]):  # node k, then its midpoint
                xl = [-INF] * 3 + list(Q_LO) + [-INF] * 6
                xu = [INF] * 3 + list(Q_HI) + [INF] * 6
                if point == 0:
                    xl, xu = x0, x0
                elif point == INTERVALS:
                    xl, xu = xf, xf
                lo += list(xl) + [-U_MAX] * 3
                hi += list(xu) + [U_MAX] * 3
        lo = [a / t for a, t in zip(lo, self.typ)]
        hi = [a / t for a, t in zip(hi, self.typ)]
        return lo, hi

    @staticmethod
    def end_states(q3):
        return [0.0] * 3 + [Q0[0], Q0[1], q3] + [0.0] * 6, [0.0] * 3 + list(QF) + [0.0] * 6

    def linear_guess(self, q3):
        """dcol's default: states linear in time between the fixed end values, controls 0."""
        x0, xf = self.end_states(q3)
        out = [TF_ENERGY] if self.min_time else []
        for k in range(INTERVALS + 1):
            for tau in ([k / INTERVALS] if k == INTERVALS else [k / INTERVALS, (k + 0.5) / INTERVALS]):
                out += [(1 - tau) * a + tau * b for a, b in zip(x0, xf)] + [0.0] * NU
        return [a / t for a, t in zip(out, self.typ)]

    def gbounds(self):
        return [0.0] * self.ng_defects + [0.0] * (self.ng - self.ng_defects), \
               [0.0] * self.ng_defects + [INF] * (self.ng - self.ng_defects)


def ipopt_options(scaled, warm):
    """dcol's Ipopt settings (nlp/ipopt_solver.cpp), so that the two differ in nothing else."""
    o = {"ipopt.tol": 1e-8, "ipopt.constr_viol_tol": 1e-8, "ipopt.max_iter": 3000,
         "ipopt.linear_solver": "mumps", "ipopt.hessian_approximation": "exact",
         "ipopt.print_level": 0, "ipopt.sb": "yes", "print_time": False}
    # Pre-scaled variables stand in for dcol's user scaling, which adds no scaling of Ipopt's.
    o["ipopt.nlp_scaling_method"] = "none" if scaled else "gradient-based"
    if warm:
        o.update({"ipopt.warm_start_init_point": "yes", "ipopt.warm_start_bound_push": 1e-9,
                  "ipopt.warm_start_bound_frac": 1e-9, "ipopt.warm_start_slack_bound_push": 1e-9,
                  "ipopt.warm_start_slack_bound_frac": 1e-9,
                  "ipopt.warm_start_mult_bound_push": 1e-9, "ipopt.mu_init": 1e-6})
    return o


class Solver:
    def __init__(self, ca, tr, warm, form):
        t0 = time.perf_counter()
        opts = ipopt_options(tr.scaled, warm)
        self.s = ca.nlpsol("shuttle", "ipopt", tr.nlp, opts)
        self.build_s = tr.expr_s + time.perf_counter() - t0
        self.tr = tr

    def solve(self, q3, x0, lam_x0=None, lam_g0=None):
        lbx, ubx = self.tr.bounds(q3)
        lbg, ubg = self.tr.gbounds()
        args = {"x0": x0, "lbx": lbx, "ubx": ubx, "lbg": lbg, "ubg": ubg}
        if lam_x0 is not None:
            args.update(lam_x0=lam_x0, lam_g0=lam_g0)
        t0 = time.perf_counter()
        sol = self.s(**args)
        wall = time.perf_counter() - t0
        st = self.s.stats()
        evals = sum(v for k, v in st.items() if k.startswith("t_wall_nlp_"))
        return {"objective": self.tr.objective_unscaled(float(sol["f"])),
                "iterations": int(st["iter_count"]), "status": st["return_status"],
                "success": bool(st["success"]), "solve_s": wall, "eval_s": evals,
                "x": sol["x"], "lam_x": sol["lam_x"], "lam_g": sol["lam_g"],
                "history": [self.tr.objective_unscaled(o) for o in st["iterations"]["obj"]]}


def check_transcription(ca, solver, dump):
    """The NLP of this script against dcol's, value by value, from shuttle_table --nlp-dump.

    dcol hands Ipopt x, f, g in physical units with scale factors; here the NLP is in the scaled
    variables v = x * x_scale, so f~ = s_f f, g~ = g_scale g, and the Hessian of the Lagrangian
    with sigma~ = sigma / s_f and lambda~ = lambda / g_scale is D H D (D = 1 / x_scale). With
    `--scaling none`, every scale is 1."""
    import numpy as np
    tr = solver.tr
    q3 = 2.205 if not tr.min_time else 1.9
    xs = np.array(dump["x_scale"]) if tr.scaled else np.ones(tr.nv)
    gs = np.array(dump["g_scale"]) if tr.scaled else np.ones(tr.ng)
    sf = dump["objective_scale"] if tr.scaled else 1.0
    d = {}

    def worst(key, mine, theirs):
        mine, theirs = np.asarray(mine, float), np.asarray(theirs, float)
        d[key] = float(np.abs(mine - theirs).max() / max(np.abs(theirs).max(), 1e-300))

    lbx, ubx = tr.bounds(q3)
    fin = np.isfinite(dump["x_lower"])
    worst("x bounds", np.array(lbx)[fin] / xs[fin], np.array(dump["x_lower"])[fin])
    lbg, ubg = tr.gbounds()
    worst("g bounds", lbg, dump["g_lower"])
    worst("x0", np.array(tr.linear_guess(q3)) / xs, dump["x0"])
    v0, v1 = np.array(dump["x0"]) * xs, np.array(dump["x1"]) * xs
    jg = solver.s.get_function("nlp_jac_g")
    gf = solver.s.get_function("nlp_grad_f")
    hl = solver.s.get_function("nlp_hess_l")
    g0 = jg(v0, [])[0].full().ravel()
    g1, j1 = [a.full() for a in jg(v1, [])]
    f1, grad1 = [a.full().ravel() for a in gf(v1, [])]
    worst("g at x0", g0, np.array(dump["g0"]) * gs)
    worst("g at x1", g1.ravel(), np.array(dump["g1"]) * gs)
    worst("f at x1", f1, [dump["f1"] * sf])
    worst("grad f", grad1, np.array(dump["grad1"]) * sf / xs)
    jd = np.zeros((tr.ng, tr.nv))
    for r, c, val in dump["jac1"]:
        jd[r, c] += val
    worst("jacobian", j1, gs[:, None] * jd / xs[None, :])
    lam = np.array(dump["lambda"]) / gs
    h = hl(v1, [], dump["sigma"] / sf, lam).full()
    h = h + np.triu(h, 1).T
    hd = np.zeros((tr.nv, tr.nv))
    for r, c, val in dump["hess1"]:
        hd[r, c] += val
    hd = hd + np.tril(hd, -1).T
    worst("hessian", h, hd / xs[:, None] / xs[None, :])
    return d


# ---------------------------------------------------------------------------------------------

def run_dcol(build, skip):
    if skip:
        with open(skip) as fh:
            text = fh.read()
    else:
        exe = os.path.join(build, "bench", "shuttle_table")
        # Exit code 1 only says that some solve failed; the rows say which.
        text = subprocess.run([exe, "--json", "--iterates"], text=True,
                              stdout=subprocess.PIPE).stdout
    return [json.loads(line) for line in text.splitlines() if line.strip()]


def same_path(d_hist, c_obj):
    """How many leading iterates have the same objective in both runs (1e-6 relative): the two
    Ipopt builds differ (dcol links the system's, CasADi bundles its own), so rounding alone
    separates them eventually; this says when."""
    k = 0
    for dh, co in zip(d_hist, c_obj):
        if abs(dh[0] - co) > 1e-6 * max(1.0, abs(dh[0])):
            break
        k += 1
    return k


def from_dcol(tr, d):
    """dcol's final primal-dual point in this NLP's variables. dcol's multipliers belong to the
    physical NLP; for f~ = s_f f(D v), g~ = G g(D v) the same KKT point has lambda~ = s_f lambda / G
    and bound multipliers s_f D (z_U - z_L) (CasADi's sign: positive at an upper bound)."""
    sf = tr.objective_scale
    gs = tr.g_scale
    x = [a / t for a, t in zip(d["x"], tr.typ)]
    lam_x = [sf * t * (zu - zl) for t, zl, zu in zip(tr.typ, d["z_L"], d["z_U"])]
    lam_g = [sf * l / g for l, g in zip(d["lambda"], gs)]
    return x, lam_x, lam_g


def note(d, c):
    if d["status"].startswith("solved") and c["success"]:
        r = abs(d["objective"] - c["objective"]) / abs(d["objective"])
        if r <= 1e-6:
            return r, "same optimum"
        lower = "dcol" if d["objective"] < c["objective"] else "CasADi"
        return r, "different local optima (%s's lower)" % lower
    if not c["success"]:
        return float("nan"), "CasADi: %s" % c["status"]
    return float("nan"), "dcol: %s" % d["status"]


def main():
    ensure_venv()
    import casadi as ca
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"))
    ap.add_argument("--form", choices=["sx", "map"], default="sx",
                    help="sx: the whole NLP one expanded SX graph; map: MX with one mapped call "
                         "of the dynamics Function over all points")
    ap.add_argument("--scaling", choices=["dcol", "none"], default="dcol")
    ap.add_argument("--checks", type=int, default=20, help="random states for the model check")
    ap.add_argument("--skip-dcol", help="read shuttle_table --json output from this file")
    args = ap.parse_args()
    t_start = time.perf_counter()
    shuttle_table = os.path.join(args.build, "bench", "shuttle_table")
    dumps = [json.loads(line) for line in subprocess.check_output(
        [shuttle_table, "--nlp-dump"], text=True).splitlines()]
    scaled = args.scaling == "dcol"

    t0 = time.perf_counter()
    fns = model(ca)
    print("CasADi model (SX; kinetic energy, Lagrange's equations, M solved symbolically): %.2f s;"
          " f(x, u) has %d SX instructions." % (time.perf_counter() - t0, fns["f"].n_instructions()))
    check_model(ca, fns, shuttle_table, args.checks)

    dcol_rows = run_dcol(args.build, args.skip_dcol)

    energy = Transcription(ca, fns, False, args.form, dumps[0] if scaled else None)
    cold = Solver(ca, energy, False, args.form)
    warm = Solver(ca, energy, True, args.form)
    timeopt = Transcription(ca, fns, True, args.form, dumps[1] if scaled else None)
    tsolver = Solver(ca, timeopt, False, args.form)
    print("CasADi builds (%s, scaling %s; expression graph + nlpsol with the exact Hessian): "
          "energy %.1f s (again %.1f s for the warm-start solver: same NLP, other options), "
          "time %.1f s; %d variables, %d constraints (time: %d variables)." % (
              args.form, args.scaling, cold.build_s, warm.build_s, tsolver.build_s, energy.nv,
              energy.ng, timeopt.nv))
    for name, solver, dump in (("energy q3(0)=2.205", cold, dumps[0]),
                               ("time q3(0)=1.9", tsolver, dumps[1])):
        d = check_transcription(ca, solver, dump)
        print("NLP against dcol's (%s; max relative difference): %s." % (
            name, ", ".join("%s %.1e" % kv for kv in d.items())))
    print()
    sys.stdout.flush()

    # CasADi's runs, in dcol's row order (cold members, the warm chain, then the route), so
    # that each row prints as soon as it is done.
    state = {"prev": None, "energy_19": []}
    tsolver_warm = None

    def casadi_row(key, d_rows):
        mode, q3 = key
        if mode == "cold":
            c = cold.solve(q3, energy.linear_guess(q3))
            if q3 == 1.9:
                state["energy_19"].append(("cold", c))
            return c, cold.build_s, ""
        if mode == "warm":
            prev = state["prev"]
            if prev is None:  # the chain starts from the linear guess, as dcol's does
                c, b = cold.solve(q3, energy.linear_guess(q3)), cold.build_s
            else:
                c, b = warm.solve(q3, prev["x"], prev["lam_x"], prev["lam_g"]), warm.build_s
            if c["success"]:
                state["prev"] = c
            if q3 == 1.9:
                state["energy_19"].append(("warm chain", c))
            return c, b, ""
        # The route: minimum time from a minimum-energy solution of q3(0) = 1.9 (t_f = 100 s,
        # primal only). dcol's starts from its cold one; CasADi's from its own solution with the
        # same optimum if it has one (cold first), else from its first successful one.
        ref = sorted((r["mode"] != "cold", r["objective"]) for r in d_rows
                     if r["problem"].startswith("energy") and abs(r["q3_initial"] - 1.9) < 1e-9)
        good = [(n, c) for n, c in state["energy_19"] if c["success"]]
        same = [(n, c) for n, c in good
                if ref and abs(c["objective"] - ref[0][1]) <= 1e-6 * abs(ref[0][1])]
        if not (same or good):
            return {"objective": float("nan"), "iterations": 0, "status": "no energy solution",
                    "success": False, "solve_s": 0.0, "eval_s": 0.0, "history": []}, 0.0, ""
        name, start = (same or good)[0]
        physical = [a * t for a, t in zip(start["x"].full().ravel(), energy.typ)]
        x0 = [a / t for a, t in zip([TF_ENERGY] + physical, timeopt.typ)]
        return tsolver.solve(1.9, x0), tsolver.build_s, "CasADi's route starts from its %s " \
            "energy solution (J %.9g); " % (name, start["objective"])

    print("| problem | mode | J dcol | J CasADi | rel diff | iter dcol | iter CasADi | same "
          "path for | dcol ms total / solve | CasADi ms total / solve | ratio total | "
          "ratio solve | ms/iter dcol / CasADi | notes |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    sums = {"d_tot": 0.0, "c_solve": 0.0, "d_iter": 0, "c_iter": 0, "d_solve": 0.0,
            "d_eval": 0.0, "c_eval": 0.0}
    for d in dcol_rows:
        key = (d["mode"], round(d["q3_initial"], 3))
        c, build_s, prefix = casadi_row(key, dcol_rows)
        r, text = note(d, c)
        text = prefix + text
        if not text.endswith("same optimum") and d["status"].startswith("solved") and "x" in d:
            # Is dcol's point a solution of this NLP for CasADi's Ipopt too? Restart there with
            # its multipliers: a KKT point of the same NLP is accepted within a few iterations.
            if key[0] == "route":
                if tsolver_warm is None:
                    tsolver_warm = Solver(ca, timeopt, True, args.form)
                solver, tr = tsolver_warm, timeopt
            else:
                solver, tr = warm, energy
            x, lam_x, lam_g = from_dcol(tr, d)
            e = solver.solve(key[1], x, lam_x, lam_g)
            text += "; CasADi from dcol's optimum: %s, J %.9g in %d iterations" % (
                "converged" if e["success"] else e["status"], e["objective"], e["iterations"])
        starts_alike = bool(c["history"]) and bool(d["history"]) and abs(
            c["history"][0] - d["history"][0][0]) <= 1e-6 * max(1.0, abs(d["history"][0][0]))
        path = str(same_path(d["history"], c["history"])) if starts_alike else "start differs"
        d_tot = d["setup_s"] + d["solve_s"]
        c_tot = build_s + c["solve_s"]
        sums["d_tot"] += d_tot
        sums["d_solve"] += d["solve_s"]
        sums["c_solve"] += c["solve_s"]
        sums["d_iter"] += d["iterations"]
        sums["c_iter"] += c["iterations"]
        sums["d_eval"] += d["eval_s"]
        sums["c_eval"] += c["eval_s"]
        print("| %s | %s | %.9g | %.9g | %.1e | %d | %d | %s | %.0f / %.0f | %.0f / %.0f | %.3f | "
              "%.3f | %.2f / %.1f | %s |" % (
                  d["problem"], d["mode"], d["objective"], c["objective"], r, d["iterations"],
                  c["iterations"], path, 1e3 * d_tot,
                  1e3 * d["solve_s"], 1e3 * c_tot, 1e3 * c["solve_s"], d_tot / c_tot,
                  d["solve_s"] / c["solve_s"], 1e3 * d["solve_s"] / max(d["iterations"], 1),
                  1e3 * c["solve_s"] / max(c["iterations"], 1), text))
        sys.stdout.flush()
    builds = cold.build_s + warm.build_s + tsolver.build_s
    print()
    print("All %d solves: dcol %.1f s (set-up included); CasADi %.1f s (three builds %.1f s + "
          "solves %.1f s; the restarts from dcol's optima are checks, not counted). Mean time per "
          "iteration: dcol %.2f ms (%.0f %% in evaluations), CasADi %.1f ms (%.0f %% in "
          "evaluations). Script wall time %.0f s." % (
              len(dcol_rows), sums["d_tot"], builds + sums["c_solve"], builds, sums["c_solve"],
              1e3 * sums["d_solve"] / sums["d_iter"], 100 * sums["d_eval"] / sums["d_solve"],
              1e3 * sums["c_solve"] / sums["c_iter"], 100 * sums["c_eval"] / sums["c_solve"],
              time.perf_counter() - t_start))


if __name__ == "__main__":
    main()
