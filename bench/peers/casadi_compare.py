#!/usr/bin/env python3
"""Side-by-side comparison of dcol and CasADi on the validation problems.

Creates its own virtual environment (bench/peers/.venv) with CasADi from PyPI on first use, states
each problem in CasADi with the separated Hermite-Simpson scheme on the same uniform mesh, the
same initial guess as dcol's default, exact Hessian and the same Ipopt tolerance (1e-8), runs
dcol's bench/end_to_end --json for the same rows, and prints both objectives, iteration counts and
wall times (set-up included) with their ratio.

Usage: bench/peers/casadi_compare.py [--build build] [--sizes 50,200,1000]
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
    python = os.path.join(VENV, "bin", "python")
    if os.environ.get("DCOL_PEERS_INSIDE") == "1":
        return
    if not os.path.exists(python):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
        subprocess.check_call([python, "-m", "pip", "install", "-q", CASADI])
    env = dict(os.environ, DCOL_PEERS_INSIDE="1")
    os.execve(python, [python] + sys.argv, env)


def hermite_simpson(ca, f, x, u, xm, um, h):
    """Separated Hermite-Simpson defects for one interval."""
    fa, fb, fm = f(x[0], u[0]), f(x[1], u[1]), f(xm, um)
    simpson = x[1] - x[0] - h / 6 * (fa + 4 * fm + fb)
    interp = xm - (x[0] + x[1]) / 2 - h / 8 * (fa - fb)
    return [simpson, interp]


class Phase:
    """One phase's variables on a uniform mesh, with dcol's default linear guess."""

    def __init__(self, ca, opti_vars, n, nx, nu, f, x_lo, x_hi, u_lo, u_hi, xa, xb, ua):
        self.n, self.nx, self.nu, self.f = n, nx, nu, f
        self.X = [ca.SX.sym("x%d" % k, nx) for k in range(n + 1)]
        self.U = [ca.SX.sym("u%d" % k, nu) for k in range(n + 1)]
        self.XM = [ca.SX.sym("xm%d" % k, nx) for k in range(n)]
        self.UM = [ca.SX.sym("um%d" % k, nu) for k in range(n)]
        for k in range(n + 1):
            tau = k / n
            opti_vars.add(self.X[k], x_lo(k), x_hi(k), [(1 - tau) * a + tau * b for a, b in zip(xa, xb)])
            opti_vars.add(self.U[k], u_lo, u_hi, ua)
            if k < n:
                tm = (k + 0.5) / n
                opti_vars.add(self.XM[k], x_lo(-1), x_hi(-1), [(1 - tm) * a + tm * b for a, b in zip(xa, xb)])
                opti_vars.add(self.UM[k], u_lo, u_hi, ua)

    def defects(self, ca, duration):
        h = duration / self.n
        g = []
        for k in range(self.n):
            g += hermite_simpson(ca, self.f, self.X[k:k + 2], self.U[k:k + 2], self.XM[k], self.UM[k], h)
        return g

    def simpson(self, duration, integrand):
        h = duration / self.n
        return sum(h / 6 * (integrand(self.X[k], self.U[k]) + 4 * integrand(self.XM[k], self.UM[k])
                            + integrand(self.X[k + 1], self.U[k + 1])) for k in range(self.n))


class Vars:
    def __init__(self):
        self.syms, self.lo, self.hi, self.x0 = [], [], [], []

    def add(self, sym, lo, hi, guess):
        self.syms.append(sym)
        self.lo += list(lo)
        self.hi += list(hi)
        self.x0 += [min(max(g, l), u) for g, l, u in zip(guess, lo, hi)]


INF = float("inf")


def build(ca, name, n):
    """Returns (vars, objective, constraints) for problem `name` on n intervals."""
    v = Vars()
    di = lambda x, u: ca.vertcat(x[1], u[0])
    free = lambda nx: (lambda k: [-INF] * nx)
    if name == "brachistochrone":
        g, xf = 1.0, 1.0
        tf_opt = math.pi * math.sqrt(xf / math.pi / g)
        tf = ca.SX.sym("tf")
        v.add(tf, [0.01], [10 * tf_opt], [1.2 * tf_opt])
        f = lambda x, u: ca.vertcat(x[2] * ca.cos(u[0]), x[2] * ca.sin(u[0]), g * ca.sin(u[0]))
        lo = lambda k: [0, 0, 0] if k == 0 else ([xf, -INF, 0] if k == n else [-INF, -INF, 0])
        hi = lambda k: [0, 0, 0] if k == 0 else ([xf, INF, INF] if k == n else [INF, INF, INF])
        ph = Phase(ca, v, n, 3, 1, f, lo, hi, [-math.pi / 2], [math.pi], [0, 0, 0],
                   [xf, 0.5 * xf, math.sqrt(g * xf)], [0.5])
        return v, tf, ph.defects(ca, tf), []
    if name in ("bryson_denham", "double_integrator_min_energy", "double_integrator_min_time"):
        if name == "bryson_denham":
            a, b, l = [0, 1], [0, -1], 1 / 9
        else:
            a, b, l = [0, 0], [1, 0], INF
        lo = lambda k: a if k == 0 else (b if k == n else [-INF, -INF])
        hi = lambda k: a if k == 0 else (b if k == n else [l, INF])
        if name == "double_integrator_min_time":
            tf = ca.SX.sym("tf")
            v.add(tf, [0.1], [10], [1.5])
            ph = Phase(ca, v, n, 2, 1, di, lo, hi, [-1], [1], a, b, [0])
            return v, tf, ph.defects(ca, tf), []
        ph = Phase(ca, v, n, 2, 1, di, lo, hi, [-INF], [INF], a, b, [0])
        return v, ph.simpson(1.0, lambda x, u: 0.5 * u[0] ** 2), ph.defects(ca, 1.0), []
    if name == "two_phase_min_time":
        t1, tf = ca.SX.sym("t1"), ca.SX.sym("tf")
        v.add(t1, [0.05], [5], [0.7])
        one = Phase(ca, v, n, 2, 1, di, lambda k: [0, 0] if k == 0 else [-INF, -INF],
                    lambda k: [0, 0] if k == 0 else [INF, INF], [0], [1], [0, 0], [0, 0], [0])
        v.add(tf, [0.1], [10], [1.6])
        t0b = ca.SX.sym("t0b")
        v.add(t0b, [0.05], [5], [0.7])
        two = Phase(ca, v, n, 2, 1, di, lambda k: [1, 0] if k == n else [-INF, -INF],
                    lambda k: [1, 0] if k == n else [INF, INF], [-1], [0], [0, 0], [1, 0], [0])
        link = [two.X[0] - one.X[n], t0b - t1]
        return v, tf, one.defects(ca, t1) + two.defects(ca, tf - t0b) + link + [tf - t0b], [0]
    raise ValueError(name)


def solve_casadi(ca, name, n):
    t0 = time.perf_counter()
    v, J, g, ineq = build(ca, name, n)
    x = ca.vertcat(*v.syms)
    gexpr = ca.vertcat(*g)
    lbg = [0.0] * gexpr.shape[0]
    ubg = [0.0] * gexpr.shape[0]
    if ineq:  # the last row of two_phase is tf - t0b >= 0
        ubg[-1] = INF
    opts = {"ipopt.tol": 1e-8, "ipopt.constr_viol_tol": 1e-8, "ipopt.print_level": 0,
            "print_time": False, "ipopt.sb": "yes", "ipopt.linear_solver": "mumps",
            "ipopt.hessian_approximation": "exact"}
    solver = ca.nlpsol("s", "ipopt", {"x": x, "f": J, "g": gexpr}, opts)
    t1 = time.perf_counter()
    sol = solver(x0=v.x0, lbx=v.lo, ubx=v.hi, lbg=lbg, ubg=ubg)
    t2 = time.perf_counter()
    stats = solver.stats()
    return {"objective": float(sol["f"]), "iterations": stats["iter_count"],
            "status": stats["return_status"], "setup_s": t1 - t0, "solve_s": t2 - t1}


def main():
    ensure_venv()
    import casadi as ca
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"))
    ap.add_argument("--sizes", default="50,200,1000")
    args = ap.parse_args()
    sizes = [int(s) for s in args.sizes.split(",")]
    out = subprocess.check_output([os.path.join(args.build, "bench", "end_to_end"), "--json"], text=True)
    dcol_rows = {(r["problem"], r["N"]): r for r in map(json.loads, out.splitlines())}
    print("| problem | N | J dcol | J CasADi | iter dcol | iter CasADi | dcol ms (total) | "
          "CasADi ms (total / setup / solve) | dcol / CasADi |")
    print("|---|---|---|---|---|---|---|---|---|")
    for (name, n), d in sorted(dcol_rows.items()):
        if n not in sizes:
            continue
        c = solve_casadi(ca, name, n)
        dt = d["setup_s"] + d["solve_s"]
        ct = c["setup_s"] + c["solve_s"]
        print("| %s | %d | %.9g | %.9g | %d | %d | %.1f | %.1f / %.1f / %.1f | %.2f |" % (
            name, n, d["objective"], c["objective"], d["iterations"], c["iterations"], 1e3 * dt,
            1e3 * ct, 1e3 * c["setup_s"], 1e3 * c["solve_s"], dt / ct))
        sys.stdout.flush()


if __name__ == "__main__":
    main()
