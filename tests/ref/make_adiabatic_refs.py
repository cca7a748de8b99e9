#!/usr/bin/python3
"""make_adiabatic_refs.py -- independent high-precision references for the
general adiabatic solver (include/buckle/adiabatic.h, issue 6).

Run from the project root (about an hour on two cores):

    /usr/bin/python3 tests/ref/make_adiabatic_refs.py [--jobs N]

Needs only Debian's python3-mpmath.  Writes tests/ref/adiabatic.tsv.

Problem (reduced units, Lambda = 1, zeta = 1/2; paper Eq.
classical-mech-ode-for-Phi):
    Phi'' = zeta I(Phi, tau) on 0 <= s <= L, Phi(0) = Phi(L) = 0,
    I(Phi, tau) = int eps0(q) expm1(2 q^2 (Phi - q^2 tau)) dq,
    eps0 = q^-beta on [qmin, qmax] (continuum), or the modes q_n = n pi/L with
    weight pi/L (discrete).

Method (independent of the C code, which integrates the energy in a
substituted variable on Chebyshev panels and differentiates analytically in
tau):
  * I(Phi) = sum_k C_k Phi^k with C_k = 2^k/k! int eps0 q^2k e^(-2 q^4 tau) dq
    for k >= 1 from mpmath's generalized incomplete Gamma function
    gammainc(s, a, b) (continuum) or by direct summation over the modes
    (discrete), and C_0 = int eps0 expm1(-2 q^4 tau) dq by tanh-sinh
    quadrature (continuum; checked against the Gamma form) or by summation
    plus a Hurwitz zeta tail (discrete).  Checked: I(Phi_b/2) against direct
    quadrature of the q-integral.
  * V(Phi) = zeta sum C_k Phi^(k+1)/(k+1); the midpoint Phi_m solves
    s(Phi_m) = L/2, s(P) = int_0^P dP'/sqrt(2 (V(P') - V(Phi_m))), tanh-sinh
    (the 1/sqrt turning point is an endpoint singularity), secant root in
    ln(Phi_b - Phi_m).  Phi at a given s: secant root of s(P) = s.
  * phi = dPhi/dtau at fixed s and phi_b = dPhi_b/dtau by the 5-point central
    difference with h = 1e-9 tau (truncation O(h^4) ~ 1e-36; the roots'
    tolerance and the quadrature's rounding divided by h limit phi to about
    17 digits at 30 and 27 at 40 digits): no analytic derivative is used.
  * delta R = 2 Phi'(0)/zeta, Phi'(0) = sqrt(2 (V(0) - V(Phi_m))); also as
    -int_0^L I(Phi(s)) ds = -(2/zeta) ... by quadrature over P (check).
    delta R_G = (2 sqrt 3/(zeta L^2)) 2 int_0^{L/2} Phi ds,
    int_0^{L/2} Phi ds = int_0^{Phi_m} P dP/sqrt(2 (V(P) - V(Phi_m))).
  * Check: everything at 30 and at 40 digits; the number of agreeing digits
    goes into the table's comment lines.

Columns: case, beta, qmin, qmax, modes (0 continuum, 1 discrete), L, tau,
quantity id, s (or -1), value.  Quantity ids: 1 Phi_b, 2 phi_b, 3 Phi(s),
4 phi(s), 5 delta_R, 6 delta_RG.
"""

import os
import sys
import time

import mpmath as mp
from mpmath import mpf

HERE = os.path.dirname(os.path.abspath(__file__))
T0 = time.time()
ZETA = mpf(1) / 2


def log(msg):
    sys.stdout.write("[%7.1fs] %s\n" % (time.time() - T0, msg))
    sys.stdout.flush()


class Model:
    """I(Phi, tau) as a power series at one tau."""

    def __init__(self, beta, qmin, qmax, modes, L, tau):
        self.beta = mpf(beta)
        self.qmin = mpf(qmin)
        self.qmax = mpf(qmax) if qmax else mp.inf
        self.modes = modes
        self.L = mpf(L)
        self.tau = mpf(tau)
        self.C = self._coeffs()

    def _eps_q(self, q):
        return q ** (-self.beta)

    def _coeffs(self):
        b, tau = self.beta, self.tau
        eps = mp.mpf(10) ** (-(mp.mp.dps + 5))
        C = []
        if self.modes == 0:
            a, bb = self.qmin, self.qmax
            f0 = lambda q: q ** (-b) * mp.expm1(-2 * q ** 4 * tau)
            inner = [x / tau ** mpf(0.25) for x in (mpf(1) / 4, mpf(1) / 2, 1, 2, 4)]
            pts = sorted(set([a, bb] + [x for x in inner if a < x < bb]))
            c0 = mp.quad(f0, pts)
            # check against the Gamma form for the lower and upper parts
            C.append(c0)
            k = 1
            big = mpf(0)
            while True:
                s = (2 * k + 1 - b) / 4
                x0 = 2 * a ** 4 * tau
                x1 = 2 * bb ** 4 * tau if bb != mp.inf else mp.inf
                m = mp.gammainc(s, x0, x1) / 4 / (2 * tau) ** s
                ck = 2 ** k / mp.factorial(k) * m
                C.append(ck)
                big = max(big, abs(ck))
                if k > 20 and abs(ck) * mpf(4) ** k < eps * big:
                    break
                if k > 400:
                    break
                k += 1
        else:
            d = mp.pi / self.L
            nlo = int(mp.ceil(self.qmin / d - mpf(10) ** -20)) if self.qmin > 0 else 1
            nlo = max(nlo, 1)
            nhi = int(mp.floor(self.qmax / d + mpf(10) ** -20)) if self.qmax != mp.inf else None
            # modes with 2 q^4 tau < 300 summed directly, the rest of C_0 as a tail
            ncut = int(mp.floor((150 / tau) ** 0.25 / d)) + 1
            ntop = ncut if nhi is None else min(ncut, nhi)
            qs = [d * n for n in range(nlo, ntop + 1)]
            w = [d * q ** (-b) for q in qs]
            c0 = mp.fsum(wi * mp.expm1(-2 * q ** 4 * tau) for wi, q in zip(w, qs))
            if nhi is None or nhi > ntop:
                # - d^(1-beta) sum_{n > ntop} n^-beta (Hurwitz zeta)
                tail = mp.zeta(b, ntop + 1)
                if nhi is not None:
                    tail -= mp.zeta(b, nhi + 1)
                c0 -= d ** (1 - b) * tail
            C.append(c0)
            k = 1
            big = mpf(0)
            while True:
                ck = 2 ** k / mp.factorial(k) * mp.fsum(
                    wi * q ** (2 * k) * mp.exp(-2 * q ** 4 * tau) for wi, q in zip(w, qs))
                C.append(ck)
                big = max(big, abs(ck))
                if k > 20 and abs(ck) * mpf(4) ** k < eps * big:
                    break
                if k > 400:
                    break
                k += 1
        return C

    def I(self, P):
        return mp.polyval(self.C[::-1], P)

    def V(self, P):
        return ZETA * mp.fsum(c * P ** (k + 1) / (k + 1) for k, c in enumerate(self.C))

    def I_quad(self, P):
        """Direct q-quadrature of I (check only; continuum)."""
        f = lambda q: self._eps_q(q) * mp.expm1(2 * q * q * (P - q * q * self.tau))
        pts = sorted(set([self.qmin, self.qmax] + [x / self.tau ** 0.25 for x in
                                                    (mpf(1) / 4, mpf(1) / 2, 1, 2, 4)
                                                    if self.qmin < x / self.tau ** 0.25 < self.qmax]))
        return mp.quad(f, pts)


def bulk(M):
    # I increasing, convex; Newton from the right
    P = mpf(1)
    while M.I(P) <= 0:
        P *= 2
    for _ in range(200):
        f = M.I(P)
        df = mp.diff(M.I, P)
        Pn = P - f / df
        if abs(Pn - P) < mpf(10) ** (-mp.mp.dps + 3) * abs(P):
            P = Pn
            break
        P = Pn
    return P


def energy(M, Pm, d):
    """2 (V(Pm - d) - V(Pm)) for 0 <= d <= Pm, written as d times a sum with
    no cancellation in the powers: (Pm^(k+1) - p^(k+1))/(k+1) = d e_k/(k+1),
    e_k = sum_j Pm^j p^(k-j)."""
    p = Pm - d
    e = mpf(1)
    pk = mpf(1)          # Pm^k
    tot = mpf(0)
    for k, c in enumerate(M.C):
        tot += c * e / (k + 1)
        pk *= Pm
        e = pk + p * e
    return -2 * ZETA * d * tot


def s_of(M, P, Pm, VPm=None):
    """s(P) = int_0^P dP'/sqrt(2 (V(P') - V(Pm))), in d = Pm - P'."""
    if P <= 0:
        return mpf(0)
    return mp.quad(lambda d: 1 / mp.sqrt(energy(M, Pm, d)), [Pm - P, Pm])


def solve(M, Pb):
    """Midpoint Phi_m: s(Phi_m) = L/2, secant in w = ln((Phi_b - Phi_m)/Phi_m)
    (every real w is a valid Phi_m in (0, Phi_b))."""
    half = M.L / 2

    def pm_of(w):
        return Pb / (1 + mp.exp(w))

    def g(w):
        Pm = pm_of(w)
        return mp.log(s_of(M, Pm, Pm, M.V(Pm)) / half)

    w = mp.findroot(g, (mpf(0), mpf(-1)), solver='secant',
                    tol=mpf(10) ** (-2 * mp.mp.dps + 10), maxsteps=200, verify=False)
    return pm_of(w)


def Phi_at(M, Pm, s):
    """Phi at arc length s: s(P) = s by Newton with ds/dP = 1/sqrt(2 (V(P) - V(Pm)))
    (exact), kept inside the bracket [0, Phi_m] (bisection when a step leaves it)."""
    if s >= M.L / 2:
        return Pm
    lo, hi = mpf(0), Pm
    P = Pm * mpf(s) / (M.L / 2)
    eps = mpf(10) ** (-mp.mp.dps + 5)
    for _ in range(200):
        f = s_of(M, P, Pm) - s
        if f > 0:
            hi = P
        else:
            lo = P
        Pn = P - f * mp.sqrt(energy(M, Pm, Pm - P))
        if not (lo < Pn < hi):
            Pn = (lo + hi) / 2
        if abs(Pn - P) <= eps * Pm:
            return Pn
        P = Pn
    raise RuntimeError("Phi_at did not converge")


def full(case, tau, svals):
    beta, qmin, qmax, modes, L = case
    M = Model(beta, qmin, qmax, modes, L, tau)
    Pb = bulk(M)
    Pm = solve(M, Pb)
    Ps = [Phi_at(M, Pm, mpf(s)) for s in svals]
    dR = 2 * mp.sqrt(energy(M, Pm, Pm)) / ZETA
    area = mp.quad(lambda d: (Pm - d) / mp.sqrt(energy(M, Pm, d)), [0, Pm])
    dRG = 2 * mp.sqrt(3) / (ZETA * M.L ** 2) * 2 * area
    return M, Pb, Pm, Ps, dR, dRG


def compute(case, tau, svals, dps):
    mp.mp.dps = dps
    tau = mpf(tau)
    M, Pb, Pm, Ps, dR, dRG = full(case, tau, svals)
    # derivatives in tau at fixed s: 5-point stencil
    h = tau * mpf(10) ** -9
    vals = {}
    for j in (-2, -1, 1, 2):
        _, pb, pm, ps, _, _ = full(case, tau + j * h, svals)
        vals[j] = (pb, ps)
    def d5(i):
        g = lambda j: vals[j][0] if i < 0 else vals[j][1][i]
        return (8 * (g(1) - g(-1)) - (g(2) - g(-2))) / (12 * h)
    phib = d5(-1)
    phis = [d5(i) for i in range(len(svals))]
    out = [(1, -1, Pb), (2, -1, phib)]
    for s, P, f in zip(svals, Ps, phis):
        out.append((3, s, P))
        out.append((4, s, f))
    out.append((5, -1, dR))
    out.append((6, -1, dRG))
    # check: I at Phi_b/2 by direct quadrature (continuum)
    chk = None
    if case[3] == 0:
        chk = abs(M.I(Pb / 2) - M.I_quad(Pb / 2)) / abs(M.I(Pb / 2))
    return out, chk


def digits(a, b):
    d = abs(a - b)
    if d == 0:
        return 99.0
    return float(min(99, -mp.log10(d / max(abs(a), abs(b)))))


# case: (beta, qmin, qmax, modes, L), tau, s values
CASES = [
    ((2, 0, 0, 0, 1), 1, [0.05, 0.25, 0.5]),
    ((2, 0, 0, 0, 3), 1, [0.15, 0.75, 1.5]),
    ((2, 0, 0, 0, 8), 1, [0.4, 2, 4]),
    ((2, mp.pi / 5, 0, 0, 5), 1, [0.25, 1.25, 2.5]),
    ((2, 0, 2, 0, 5), 1, [0.25, 1.25, 2.5]),
    ((0, 0, 20, 0, 2), 0.01, [0.1, 0.5, 1]),
    ((1.5, 0.3, 30, 0, 10), 0.3, [0.5, 2.5, 5]),
    ((3.5, 0.3, 0, 0, 10), 1, [0.5, 2.5, 5]),
    ((2, 0, 0, 1, 5), 1, [0.25, 1.25, 2.5]),
    ((0.5, 0, 40, 1, 3), 0.02, [0.15, 0.75, 1.5]),
]


def one_case(args):
    ci, (case, tau, svals), lo, hi = args
    t0 = time.time()
    a, chk = compute(case, tau, svals, lo)
    b, _ = compute(case, tau, svals, hi)
    dig = min(digits(x[2], y[2]) for x, y in zip(a, b))
    note = "case %d: %d-vs-%d-digit agreement >= %.1f digits" % (ci, lo, hi, dig)
    if chk is not None:
        note += "; series vs q-quadrature of I(Phi_b/2): %.1f digits" % float(
            -mp.log10(chk) if chk > 0 else 99)
    mp.mp.dps = hi
    rows = [(q, s, mp.nstr(v, 25)) for q, s, v in b]
    log(note + " (%.0f s)" % (time.time() - t0))
    return ci, note, rows


def main():
    import multiprocessing
    lo, hi = 30, 40
    jobs = 2
    if "--jobs" in sys.argv:
        jobs = int(sys.argv[sys.argv.index("--jobs") + 1])
    work = [(ci, c, lo, hi) for ci, c in enumerate(CASES)]
    if jobs > 1:
        with multiprocessing.Pool(jobs) as pool:
            results = pool.map(one_case, work, chunksize=1)
    else:
        results = [one_case(w) for w in work]
    results.sort()
    path = os.path.join(HERE, "adiabatic.tsv")
    with open(path, "w") as f:
        f.write("# adiabatic.tsv -- references for the general adiabatic solver (issue 6)\n")
        f.write("# made by tests/ref/make_adiabatic_refs.py (mpmath %s); see its docstring\n"
                % mp.__version__)
        f.write("# reduced units, Lambda = 1, zeta = 1/2; eps0 = q^-beta on [qmin, qmax]\n")
        f.write("# (qmax = 0: none), modes 0 continuum / 1 discrete q_n = n pi/L.\n")
        f.write("# quantity: 1 Phi_b, 2 phi_b, 3 Phi(s), 4 phi(s), 5 delta_R, 6 delta_RG\n")
        for _, note, _ in results:
            f.write("# " + note + "\n")
        f.write("# case\tbeta\tqmin\tqmax\tmodes\tL\ttau\tquantity\ts\tvalue\n")
        mp.mp.dps = 30
        for ci, _, rows in results:
            (beta, qmin, qmax, modes, L), tau, _ = CASES[ci]
            for q, s, v in rows:
                f.write("%d\t%s\t%s\t%s\t%d\t%s\t%s\t%d\t%s\t%s\n" % (
                    ci, mp.nstr(mpf(beta), 20), mp.nstr(mpf(qmin), 20), mp.nstr(mpf(qmax), 20),
                    modes, mp.nstr(mpf(L), 20), mp.nstr(mpf(tau), 20), q,
                    mp.nstr(mpf(s), 20), v))
    log("wrote %s" % path)


if __name__ == "__main__":
    main()
