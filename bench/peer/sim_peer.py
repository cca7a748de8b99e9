#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""sim_peer.py -- the SciPy method-of-lines peer of bench/bench_simulate.

The straightforward Python version of what libbuckle's simulator
(include/buckle/sim.h) integrates: the hinged weakly bending rod on a
uniform grid (nodes j = 0..M, r_0 = r_M = 0), bending energy of the
interior curvatures, the tension phi_e on the edges solved at every
right-hand side from the local constraint (Eq. local-const with Eq.
parallel-eq-motion, zeta = 1/2: the tridiagonal system of sim_model.c,
its row 0 replaced by the conservation law, two banded solves with
scipy.linalg.solve_banded), and the method of lines integrated by
scipy.integrate.solve_ivp(method="BDF") with a finite-difference
Jacobian: dense (every column differenced), or -- the straightforward
sparse version -- with jac_sparsity the pentadiagonal band of the local
couplings (bending and tension force; the tension's response through the
constraint is nonlocal, which BDF's Newton iteration then sees as an
inexact Jacobian).  Initial state: flat N deterministic sine modes of stored length
eps0 per length, amplitudes 2 sqrt(eps_n)/q~_n as in sim_init.c.

Usage: /usr/bin/python3 sim_peer.py M N eps0 rtol tau1,tau2,... [dense|band]
Prints one JSON line: {"tau": [...], "phi": [...], "seconds": s,
"nfev": n, "njev": n}; phi is the mean tension at each tau, seconds the
CPU time (time.process_time) of solve_ivp alone.
"""
import json
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.linalg import solve_banded
from scipy.sparse import diags

ZETA = 0.5


def setup(M, N, eps0, L=1.0):
    ds = L / M
    j = np.arange(M + 1)
    r = np.zeros(M + 1)
    for n in range(1, N + 1):
        q = np.pi * n / L
        qt = 2.0 / ds * np.sin(0.5 * q * ds)
        r += 2.0 * np.sqrt(eps0 / N) / qt * np.sin(q * j * ds)
    r[0] = r[M] = 0.0
    return ds, r[1:M]


def tension(r, M, ds):
    """phi[e] (M edges) of the full node vector r (hinged), and u0, t."""
    t = np.diff(r) / ds                      # edges 0..M-1
    c = np.zeros(M + 1)
    c[1:M] = np.diff(t) / ds                 # interior curvatures
    Kr = np.zeros(M + 1)
    Kr[1:M] = (c[0:M - 1] - 2.0 * c[1:M] + c[2:M + 1]) / ds**2
    iw = np.ones(M + 1)
    iw[0] = iw[M] = 0.0
    u0 = -iw * Kr
    e = np.arange(M)
    # row e (times ds): zeta t_e.(u_{e+1} - u_e) - V_{e+1} + V_e = 0
    diag = ZETA * (iw[e + 1] + iw[e]) * t * t
    up = np.zeros(M)                          # A[e, e+1]
    lo = np.zeros(M)                          # A[e, e-1]
    up[:-1] = -ZETA * iw[e[:-1] + 1] * t[:-1] * t[1:]
    lo[1:] = -ZETA * iw[e[1:]] * t[1:] * t[:-1]
    # V_j = (phi_j - phi_{j-1}) / ds at interior nodes (walls: V = 0)
    inner_next = (e + 1) <= M - 1
    inner_this = e >= 1
    diag += inner_next * 1.0 + inner_this * 1.0
    up[:-1] -= 1.0
    lo[1:] -= 1.0
    rhs = -(ZETA * ds * t * (u0[e + 1] - u0[e]))
    # rows 1..M-1 for phi_1.. given phi_0, then the sum row
    n = M - 1
    ab = np.zeros((3, n))
    ab[1] = diag[1:]
    ab[0, 1:] = up[1:M - 1]
    ab[2, :-1] = lo[2:M]
    y = solve_banded((1, 1), ab, rhs[1:])
    b = np.zeros(n)
    b[0] = lo[1]
    z = solve_banded((1, 1), ab, b)
    k = np.arange(M)
    S = -ZETA * ds * t * (iw[k + 1] * c[k + 1] - iw[k] * c[k])
    num = ZETA * ds * ds * np.dot(c[:M], u0[:M]) - np.dot(S[1:], y)
    den = S[0] - np.dot(S[1:], z)
    phi0 = num / den
    phi = np.empty(M)
    phi[0] = phi0
    phi[1:] = y - phi0 * z
    return phi, u0, t


def rhs(_tau, y, M, ds):
    r = np.zeros(M + 1)
    r[1:M] = y
    phi, u0, t = tension(r, M, ds)
    pt = phi * t
    force = np.zeros(M + 1)
    force[1:M] = (pt[0:M - 1] - pt[1:M]) / ds
    return (u0 + force)[1:M]


def main():
    M, N, eps0, rtol = int(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3]), float(sys.argv[4])
    taus = [float(x) for x in sys.argv[5].split(",")]
    ds, y0 = setup(M, N, eps0)
    amp = np.max(np.abs(y0))
    jac = sys.argv[6] if len(sys.argv) > 6 else "dense"
    kw = {}
    if jac == "band":  # pentadiagonal: nodes j-2 .. j+2
        n = M - 1
        kw["jac_sparsity"] = diags([np.ones(n - abs(k)) for k in range(-2, 3)], list(range(-2, 3)))
    t0 = time.process_time()
    sol = solve_ivp(rhs, (0.0, taus[-1]), y0, method="BDF", t_eval=taus, rtol=rtol,
                    atol=rtol * amp * 1e-3, args=(M, ds), first_step=1e-3 * ds**4, **kw)
    sec = time.process_time() - t0
    phis = []
    for i in range(len(taus)):
        r = np.zeros(M + 1)
        r[1:M] = sol.y[:, i]
        phis.append(float(np.mean(tension(r, M, ds)[0])))
    print(json.dumps({"tau": taus, "phi": phis, "seconds": sec, "nfev": int(sol.nfev),
                      "njev": int(sol.njev), "status": int(sol.status), "jac": jac}))


if __name__ == "__main__":
    main()
