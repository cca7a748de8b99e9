#!/usr/bin/python3
"""make_refs.py -- independent high-precision reference tables for buckle.

Run from the project root (takes about 10 minutes on 2 cores):

    /usr/bin/python3 tests/ref/make_refs.py            # regenerate all tables
    /usr/bin/python3 tests/ref/make_refs.py --jobs 1   # one worker process
    /usr/bin/python3 tests/ref/make_refs.py --only-alpha   # alpha.tsv alone

Needs only Debian's python3-mpmath (no SciPy, no pip).  It writes, next to
this script:

  alpha.tsv     similarity amplitude alpha_beta (type II), 1 < beta < 3
  profile2.tsv  type II boundary-layer profile psi, psi', chi
  alpha_c.tsv   type I existence bound alpha_c(beta), -1 < beta < 1
  profile1.tsv  type I boundary-layer profile u = psi-hat, u', chi

All computations run at the stated dps plus GUARD = 15 guard digits.
Every table starts with '#' comment lines (source, method, measured
cross-check agreement) and a '#' column-header line; data lines are
tab-separated, numbers printed with mpmath.nstr(x, 25).  Input columns
(beta, xi, alpha_inf) are exact decimals: the values were computed for
exactly the printed input.

Mathematics (reduced units, see DESIGN.md 1.3-1.5)
--------------------------------------------------
Type II (1 < beta < 3).
  F(psi) = int_0^inf q^-beta expm1(2 q^2 (psi - q^2)) dq
         = sum_k c_k psi^k,  c_k = 2^((2k-1+beta)/4) Gamma((2k+1-beta)/4) / (4 k!)
  (term-by-term integration of e^{-2q^4} e^{2 q^2 psi} - 1, the k = 0 term by
  analytic continuation of the Mellin integral; c_0 < 0, c_k > 0 for k >= 1).
  alpha_beta: F(2 sqrt(alpha)) = 0.
  * Method A (used for the table): the series, truncated when the terms at the
    upper end of the root bracket drop below 10^-(dps+10) of the largest term,
    Newton from the right (F is increasing and convex for psi > 0), at
    dps = 50 and dps = 70.
  * Method B (independent check): direct mpmath tanh-sinh quadrature of the
    integral (working precision 50 + 15 guard digits), root by the secant
    method started 0.1% off the series root.  The range is split as
      [0,1]: the leading term x = 2 q^2 psi - 2 q^4 of expm1(x) is integrated
             in closed form (2 psi/(3-beta) - 2/(5-beta): the exact pole at
             beta = 3), the rest q^-beta (expm1(x) - x) = O(q^(4-beta)) is
             integrated numerically;
      [1,Q]: numerically, unit sub-intervals;
      [Q,inf): -Q^(1-beta)/(beta-1) (the exact pole at beta = 1), with Q chosen
             so that exp(2 q^2 (psi - q^2)) < 10^-(dps+25) for q > Q.
Type II profile: psi'' = F(psi), psi(0) = 0, psi(inf) = psi_inf = 2 sqrt(alpha).
  Energy integral psi'^2 = 2[H(psi) - H(psi_inf)], H' = F.  With y = psi_inf - psi
  the Taylor shift of the (truncated) series about psi_inf, d_m = F^(m)(psi_inf)/m!
  (all terms positive: no cancellation in the shift), and d_0 := 0 exactly,
      2[H - H(psi_inf)] = y^2 E(y),  E(y) = 2 sum_{m>=1} (-1)^(m+1) d_m y^(m-1)/(m+1),
  which removes the cancellation near psi_inf.  With z = -log(y):
      xi(z) = int_{-log psi_inf}^z dz' / sqrt(E(exp(-z'))),
  a smooth integrand (the log singularity of xi(psi) becomes a linear growth).
  For each xi the root z is found by safeguarded Newton (derivative = the
  integrand); psi = psi_inf - y, psi' = y sqrt(E(y)),
  sqrt(alpha) chi = psi/2 - delta xi psi',  delta = (3-beta)/8.
  Checks: dps 45 vs dps 60; psi'(0) also as sqrt(-2 H(psi_inf)) from the
  original series; and an independent integration of the ODE
  (mpmath.odefun, Taylor method, dps 50) from xi = 0 with psi(0) = 0 and
  psi'(0) from the energy integral, compared at xi = 0.5, 1, 2, 3.
Type I (beta < 1), corrected form of the paper's equation:
  p = (1+beta)/2, c = 2 alpha_inf, G(v) = v^-p exp(c (v^2-1)),
  (1/2) u'' = G(u) - 1, u(0) = 0, u(inf) = 1,  u'^2 = 4 K(u),
  K(u) = int_u^1 (1 - G) = (1-u) - [IG(1) - IG(u)],
  IG(u) = int_0^u G = u^(1-p)/(1-p) exp(-c(1-u^2)) 1F1(1; (3-p)/2; -c u^2).
  Near u = 1 (w = 1-u <= min(1/(2c), 1/4)) K is taken instead from the Taylor
  series K = -sum_{n>=1} g_n w^(n+1)/(n+1), G(1-w) = exp(p sum w^n/n + c(w^2-2w))
  = sum g_n w^n (power-series exponential), which removes the cancellation.
  alpha_c: IG(1) = 1 (i.e. K(0) = 0), solved for c; check: the same root with
  IG(1) by quadrature, (1/(1-p)) int_0^1 exp(c (r^(2/(1-p)) - 1)) dr.
  Profile: xi(u) = int_0^u dv / (2 sqrt K(v)), integrated in r = v^(1-p)
  (p > 0; r = v for p <= 0) on v in [0, 1/2] (removes the v^(1-p) structure of
  K near v = 0, with geometric break points for K(0) -> 0), and in
  z = -log(2(1-v)) on v in [1/2, 1) (log singularity becomes linear growth;
  unit break points through the corner at w ~ 1/c for large alpha_inf).  Root
  by safeguarded Newton; u' = 2 sqrt K(u), chi = u - xi u'/2.
  Checks: dps 45 vs dps 60; K (closed form + Taylor) against direct
  quadrature of -expm1(c(v^2-1) - p log v); an ODE integration
  (mpmath.odefun) compared at several xi (from xi = 0 where G is entire,
  i.e. integer p, else from the tabulated point at xi = 0.5).

Agreement is measured as digits = -log10(|a-b| / |b|) (relative), and is
written into each table's comment.  Nothing from the C library or the SciPy
baseline is used; the baseline values are only compared with, in the report.
"""

import os
import sys
import time
import multiprocessing

import mpmath as mp
from mpmath import mpf

HERE = os.path.dirname(os.path.abspath(__file__))

# precisions
A_LO, A_HI = 50, 70          # alpha: two precisions of the series
P_LO, P_HI = 45, 60          # profiles
GUARD = 15                   # guard digits inside every computation
ODE_DPS = 50                 # odefun cross-checks
QUAD_DPS = 50                # quadrature check of alpha

T0 = time.time()


def log(msg):
    sys.stdout.write("[%7.1fs] %s\n" % (time.time() - T0, msg))
    sys.stdout.flush()


def fmt(x):
    return mp.nstr(x, 25)


def digits(a, b):
    """-log10 of the relative difference (capped at 99; exact match -> 99)."""
    a = mpf(a)
    b = mpf(b)
    d = abs(a - b)
    if d == 0:
        return 99.0
    s = max(abs(a), abs(b))
    if s == 0:
        return 99.0
    return float(min(99, -mp.log10(d / s)))


# ---------------------------------------------------------------------------
# generic helpers
# ---------------------------------------------------------------------------

def qint(f, pts, tol):
    """Integral of f over the consecutive intervals of pts (tanh-sinh), each
    interval bisected until mpmath's error estimate is below tol (absolute)."""
    total = mpf(0)
    for a, b in zip(pts[:-1], pts[1:]):
        if a != b:
            total += _qseg(f, a, b, tol, 0)
    return total


def _qseg(f, a, b, tol, depth):
    v, e = mp.quad(f, [a, b], error=True)
    if e <= tol or depth >= 14:
        if e > tol:
            log("WARNING: quad error estimate %s > tol %s on [%s, %s]"
                % (mp.nstr(e, 3), mp.nstr(tol, 3), mp.nstr(a, 8), mp.nstr(b, 8)))
        return v
    m = (a + b) / 2
    return _qseg(f, a, m, tol / 2, depth + 1) + _qseg(f, m, b, tol / 2, depth + 1)


def breakpoints(a, b, grid):
    """a, the points of the (sorted) grid strictly between a and b, b."""
    pts = [a] + [g for g in grid if a < g < b] + [b]
    return pts


def newton_monotone(xi_of, g_of, X, s0, x0, s_guess, s_min, stol, s_max=None):
    """Solve xi(s) = X for an increasing xi(s) with derivative g(s) > 0.
    xi_of(s) returns xi(s) (uses an anchor), (s0, x0) is a known point with
    x0 <= X.  Safeguarded Newton with bracket [lo, hi]."""
    lo, xlo = s0, x0
    hi = None
    s = s_guess
    if s <= lo:
        s = lo + (X - x0) / g_of(lo)
    for it in range(200):
        if s_min is not None and s < s_min:
            s = s_min
        if s_max is not None and s > s_max:
            s = (max(lo, s_min if s_min is not None else lo) + s_max) / 2 \
                if hi is None else (lo + hi) / 2
            if hi is None:
                hi = s_max
        x = xi_of(s)
        if x <= X:
            lo, xlo = s, x
        else:
            hi = s
        snew = s - (x - X) / g_of(s)
        if abs(snew - s) <= stol * max(1, abs(s)):
            return snew
        if hi is not None and hi - lo <= stol * max(1, abs(s)):
            return (lo + hi) / 2
        if not (lo < snew and (hi is None or snew < hi)):
            if hi is None:
                snew = lo + 2 * (lo - s0) + 1   # expand (not reached for g > 0)
            else:
                snew = (lo + hi) / 2
        s = snew
    raise RuntimeError("newton_monotone did not converge")


# ---------------------------------------------------------------------------
# Part 1: F_beta series, alpha_beta
# ---------------------------------------------------------------------------

def ser_coeffs(beta, psimax):
    """c_k until the terms c_k psimax^k are below 10^-(dps+10) of the largest
    (and past the peak, k > 2 psimax^2 + 5)."""
    eps = mpf(10) ** (-(mp.mp.dps + 10))
    cs = []
    k = 0
    big = mpf(0)
    quarter = mpf(1) / 4
    while True:
        c = quarter * mp.power(2, (2 * k - 1 + beta) / 4) * \
            mp.gamma((2 * k + 1 - beta) / 4) / mp.factorial(k)
        cs.append(c)
        t = abs(c) * psimax ** k
        if t > big:
            big = t
        if k > 2 * psimax ** 2 + 5 and t < eps * big:
            break
        k += 1
    return cs


def poly(cs, x):
    return mp.polyval(cs[::-1], x)


def poly_d(cs, x):
    return mp.polyval(cs[::-1], x, derivative=True)


def psi_inf_series(beta):
    """Root psi of F_beta (series), at the current precision.
    Returns (psi, coefficient list valid on [0, psi])."""
    hi = mpf(1)
    while True:
        cs = ser_coeffs(beta, hi)
        if poly(cs, hi) > 0:
            break
        hi *= 2
    # F increasing and convex on psi > 0: Newton from the right never overshoots
    x = hi
    tol = mpf(10) ** (-(mp.mp.dps - 3))
    for it in range(500):
        f, fp = poly_d(cs, x)
        dx = f / fp
        x -= dx
        if abs(dx) <= tol * x:
            f, fp = poly_d(cs, x)
            x -= f / fp
            break
    else:
        raise RuntimeError("psi_inf Newton failed for beta=%s" % beta)
    cs = ser_coeffs(beta, x * mpf('1.01'))
    return x, cs


def F_quad(beta, psi):
    """F_beta(psi) by direct quadrature (independent of the series)."""
    tol = mpf(10) ** (-(mp.mp.dps - 2))

    def xq(q):
        q2 = q * q
        return 2 * q2 * (psi - q2)

    def f0(q):
        x = xq(q)
        return q ** (-beta) * (mp.expm1(x) - x)

    I0 = qint(f0, [mpf(0), mpf(1) / 8, mpf(1) / 4, mpf(1) / 2, mpf(1)], tol) \
        + 2 * psi / (3 - beta) - mpf(2) / (5 - beta)
    L = (mp.mp.dps + 25) * mp.log(10)
    Q2 = psi / 2 + mp.sqrt(psi ** 2 / 4 + L / 2)
    Q = mp.ceil(mp.sqrt(Q2))
    pts = [mpf(1) + j for j in range(int(Q))]  # 1, 2, ..., Q
    I1 = qint(lambda q: q ** (-beta) * mp.expm1(xq(q)), pts, tol)
    I2 = -Q ** (1 - beta) / (beta - 1)
    return I0 + I1 + I2


def task_alpha(bstr):
    t = time.time()
    out = {}
    for d in (A_LO, A_HI):
        with mp.workdps(d + GUARD):
            beta = mpf(float(bstr))  # the double the C code reads (see write_alpha)
            psi, cs = psi_inf_series(beta)
            out[d] = psi ** 2 / 4
            out['nterms%d' % d] = len(cs)
    # quadrature root (secant, started 0.1 % away from the series root)
    with mp.workdps(QUAD_DPS + GUARD):
        beta = mpf(float(bstr))
        ps = 2 * mp.sqrt(out[A_HI])
        x0, x1 = ps * (1 - mpf('1e-3')), ps * (1 + mpf('1e-3'))
        f0, f1 = F_quad(beta, x0), F_quad(beta, x1)
        nev = 2
        for it in range(40):
            x2 = x1 - f1 * (x1 - x0) / (f1 - f0)
            if abs(x2 - x1) <= mpf(10) ** (-(QUAD_DPS + 5)) * x2:
                x1 = x2
                break
            x0, f0 = x1, f1
            x1, f1 = x2, F_quad(beta, x2)
            nev += 1
        out['quad'] = x1 ** 2 / 4
        out['quad_nev'] = nev
    out['time'] = time.time() - t
    return ('alpha', bstr), out


# ---------------------------------------------------------------------------
# Part 2: type II profile
# ---------------------------------------------------------------------------

def profile2_at(bstr, xis):
    beta = mpf(bstr)
    psi_inf, cs = psi_inf_series(beta)
    alpha = psi_inf ** 2 / 4
    delta = (3 - beta) / 8
    K = len(cs) - 1
    # Taylor shift: d[m] = F^(m)(psi_inf)/m!
    d = list(cs)
    for i in range(K):
        for j in range(K - 1, i - 1, -1):
            d[j] += psi_inf * d[j + 1]
    fres = d[0]          # F(psi_inf): ~ 0, dropped (psi_inf is its root)
    d[0] = mpf(0)
    e = [2 * (-1) ** j * d[j + 1] / (j + 2) for j in range(K)]
    erev = e[::-1]

    def E(y):
        return mp.polyval(erev, y)

    # cancellation in E at y = psi_inf
    canc = mp.polyval([abs(x) for x in erev], psi_inf) / E(psi_inf)
    # psi'(0): two formulas
    dpsi0 = psi_inf * mp.sqrt(E(psi_inf))
    Hc = [mpf(0)] + [cs[k] / (k + 1) for k in range(K + 1)]
    dpsi0_H = mp.sqrt(-2 * poly(Hc, psi_inf))

    z0 = -mp.log(psi_inf)

    def g(z):
        return 1 / mp.sqrt(E(mp.exp(-z)))

    grid = [z0 + j for j in range(1, 16)] + \
        [z0 + 15 * mpf('1.5') ** j for j in range(1, 30)]
    tol = mpf(10) ** (-(mp.mp.dps - 3))
    stol = mpf(10) ** (-(mp.mp.dps - 5))
    anchor = [z0, mpf(0)]

    def xi_of(z):
        za, xa = anchor
        if z >= za:
            return xa + qint(g, breakpoints(za, z, grid), tol)
        return xa - qint(g, breakpoints(z, za, grid), tol)

    rows = []
    for X in xis:
        X = mpf(X)
        if X == 0:
            rows.append((X, mpf(0), dpsi0, mpf(0), mpf(0)))
            continue
        za, xa = anchor
        z = newton_monotone(xi_of, g, X, za, xa, za + (X - xa) / g(za), z0, stol)
        y = mp.exp(-z)
        psi = psi_inf - y
        dpsi = y * mp.sqrt(E(y))
        sac = psi / 2 - delta * X * dpsi
        rows.append((X, psi, dpsi, sac / mp.sqrt(alpha), sac))
        anchor[0], anchor[1] = z, X
    info = dict(alpha=alpha, psi_inf=psi_inf, dpsi0=dpsi0, dpsi0_H=dpsi0_H,
                canc=canc, nterms=K + 1, fres=fres, cs=cs)
    return rows, info


P2_XI = ['0', '0.01', '0.1', '0.25', '0.5', '1', '1.5', '2', '3', '4', '6', '10']


def task_profile2(bstr):
    t = time.time()
    out = {}
    for d in (P_LO, P_HI):
        with mp.workdps(d + GUARD):
            rows, info = profile2_at(bstr, P2_XI)
            info.pop('cs')
            out[d] = (rows, info)
    out['time'] = time.time() - t
    return ('profile2', bstr), out


def task_ode2(bstr):
    """odefun integration of psi'' = F(psi) from xi = 0 (independent of the
    xi(psi) quadrature)."""
    t = time.time()
    with mp.workdps(ODE_DPS):
        beta = mpf(bstr)
        psi_inf, cs = psi_inf_series(beta)
        Hc = [mpf(0)] + [cs[k] / (k + 1) for k in range(len(cs))]
        dpsi0 = mp.sqrt(-2 * poly(Hc, psi_inf))
        crev = cs[::-1]
        sol = mp.odefun(lambda x, y: [y[1], mp.polyval(crev, y[0])],
                        0, [mpf(0), dpsi0])
        res = {}
        for X in ['0.5', '1', '2', '3']:
            v = sol(mpf(X))
            res[X] = (v[0], v[1])
    return ('ode2', bstr), dict(res=res, time=time.time() - t)


# ---------------------------------------------------------------------------
# Part 3: type I
# ---------------------------------------------------------------------------

def IG(v, p, c):
    """int_0^v t^-p exp(c (t^2-1)) dt (closed form)."""
    if v == 0:
        return mpf(0)
    return v ** (1 - p) / (1 - p) * mp.exp(-c * (1 - v * v)) * \
        mp.hyp1f1(1, (3 - p) / 2, -c * v * v)


def IG1_quad(p, c):
    """IG(1) by quadrature in r = v^(1-p) (p < 1)."""
    a = 2 / (1 - p)
    tol = mpf(10) ** (-(mp.mp.dps - 3))
    return qint(lambda r: mp.exp(c * (r ** a - 1)),
                [mpf(0), mpf(1) / 4, mpf(1) / 2, mpf(3) / 4, mpf(1)], tol) / (1 - p)


def alpha_c_at(p, IG1):
    """alpha_c: IG1(c) = 1, IG1 decreasing in c.  Bracket + Illinois/secant."""
    f = lambda c: IG1(c) - 1
    lo, hi = mpf(0), mpf(1) / 4
    while f(hi) > 0:
        lo, hi = hi, hi * 2
    flo, fhi = f(lo) if lo > 0 else 1 / (1 - p) - 1, f(hi)
    # Illinois
    side = 0
    tol = mpf(10) ** (-(mp.mp.dps - 4))
    for it in range(300):
        x = (lo * fhi - hi * flo) / (fhi - flo)
        fx = f(x)
        if fx > 0:
            lo, flo = x, fx
            if side == -1:
                fhi /= 2
            side = -1
        else:
            hi, fhi = x, fx
            if side == 1:
                flo /= 2
            side = 1
        if hi - lo <= tol * hi or fx == 0:
            break
    return x / 2


AC_BETAS = ['-0.9', '-0.5', '0', '0.3', '0.5', '0.8', '0.95']


def task_alpha_c(bstr):
    t = time.time()
    out = {}
    for d in (P_LO, P_HI):
        with mp.workdps(d + GUARD):
            p = (1 + mpf(bstr)) / 2
            out[d] = alpha_c_at(p, lambda c: IG(mpf(1), p, c))
    with mp.workdps(P_LO + GUARD):
        p = (1 + mpf(bstr)) / 2
        out['quad'] = alpha_c_at(p, lambda c: IG1_quad(p, c))
    out['time'] = time.time() - t
    return ('alpha_c', bstr), out


class TypeI:
    """K(u) and xi(u) for one (beta, alpha_inf) at the current precision."""

    def __init__(self, beta, alpha_inf):
        self.beta = beta
        self.p = p = (1 + beta) / 2
        self.c = c = 2 * alpha_inf
        self.IG1 = IG(mpf(1), p, c)
        self.K0 = 1 - self.IG1
        self.w0 = min(1 / (2 * c), mpf(1) / 4)
        # Taylor coefficients of G(1-w) = exp(phi(w))
        eps = mpf(10) ** (-(mp.mp.dps + 5))
        phi = [mpf(0), p - 2 * c, p / 2 + c]
        gco = [mpf(1)]
        n = 0
        small = 0
        while True:
            n += 1
            while len(phi) <= n:
                phi.append(p / len(phi))
            s = mpf(0)
            for k in range(1, n + 1):
                s += k * phi[k] * gco[n - k]
            gco.append(s / n)
            term = abs(gco[n]) * self.w0 ** n
            small = small + 1 if term < eps else 0
            if small >= 4 or n > 5000:
                break
        self.ntaylor = n
        # K = w^2 Q(w), Q = sum_j q_j w^j, q_j = -g_{j+1}/(j+2)
        self.qrev = [-gco[j + 1] / (j + 2) for j in range(n)][::-1]
        self.pos = p > 0
        self.vm = mpf(1) / 2
        self.R = self.vm ** (1 - p) if self.pos else self.vm
        self.tol = mpf(10) ** (-(mp.mp.dps - 3))

    def K(self, v, w):
        if w <= self.w0:
            return w * w * mp.polyval(self.qrev, w)
        return w - (self.IG1 - IG(v, self.p, self.c))

    def K_direct(self, u):
        """K(u) by direct quadrature of 1 - G = -expm1(c(v^2-1) - p log v)."""
        p, c = self.p, self.c
        f = lambda v: -mp.expm1(c * (v * v - 1) - p * mp.log(v))
        pts = [u]
        for k in [64, 32, 16, 8, 4, 2, 1]:
            x = 1 - mpf(k) / c
            if x > u:
                pts.append(x)
        pts.append(mpf(1))
        if u == 0 and p > 0:
            # [0, 1/2] in r = v^(1-p):  int (1 - G) dv = 1/2 - int e^.. dr/(1-p)
            a = 2 / (1 - p)
            head = mpf(1) / 2 - qint(lambda r: mp.exp(c * (r ** a - 1)),
                                     [mpf(0), (mpf(1) / 2) ** (1 - p)],
                                     self.tol) / (1 - p)
            pts = [mpf(1) / 2] + [x for x in pts[1:] if x > mpf(1) / 2]
            return head + qint(f, pts, self.tol)
        return qint(f, pts, self.tol)

    # region A: r in [0, R], v = r^(1/(1-p)) (p > 0) or v = r
    def vA(self, r):
        return r ** (1 / (1 - self.p)) if self.pos else r

    def gA(self, r):
        v = self.vA(r)
        Kv = self.K(v, 1 - v)
        if self.pos:
            if r == 0:
                return mpf(0)
            dv = r ** (self.p / (1 - self.p)) / (1 - self.p)
        else:
            dv = 1
        return dv / (2 * mp.sqrt(Kv))

    # region B: z in [0, inf), w = exp(-z)/2, v = 1 - w
    def gB(self, z):
        w = mp.exp(-z) / 2
        return w / (2 * mp.sqrt(self.K(1 - w, w)))

    def solve(self, xis):
        R = self.R
        gridA = [R * mpf(10) ** (-k) for k in (12, 10, 8, 6, 5, 4, 3)] + \
            [R * mpf(j) / 100 for j in (1, 2, 5, 10, 20, 30, 40, 50, 60, 70, 80, 90)]
        gridA.sort()
        zc = max(10, int(mp.ceil(mp.log(2 * self.c))) + 10)
        gridB = [mpf(j) for j in range(1, zc + 1)] + \
            [zc * mpf('1.5') ** j for j in range(1, 40)]
        tol, stol = self.tol, mpf(10) ** (-(mp.mp.dps - 5))
        xim = qint(self.gA, [mpf(0)] + gridA + [R], tol)
        self.xim = xim
        anchorA = [mpf(0), mpf(0)]
        anchorB = [mpf(0), xim]

        def mk(g, anchor, grid):
            def xi_of(s):
                sa, xa = anchor
                if s >= sa:
                    return xa + qint(g, breakpoints(sa, s, grid), tol)
                return xa - qint(g, breakpoints(s, sa, grid), tol)
            return xi_of

        xiA = mk(self.gA, anchorA, gridA)
        xiB = mk(self.gB, anchorB, gridB)
        rows = []
        du0 = 2 * mp.sqrt(self.K0)
        for X in xis:
            X = mpf(X)
            if X == 0:
                rows.append((X, mpf(0), du0, mpf(0)))
                continue
            if X <= xim:
                sa, xa = anchorA
                # guess from u ~ du0 X (linear start)
                vg = min(max(du0 * X, mpf(10) ** -30), self.vm / 2)
                rg = vg ** (1 - self.p) if self.pos else vg
                if rg <= sa:
                    rg = sa + (X - xa) / max(self.gA(sa), mpf(10) ** -30) if sa > 0 else sa + R / 100
                r = newton_monotone(xiA, self.gA, X, sa, xa, rg, mpf(0), stol, R)
                if r > R:
                    r = R
                anchorA[0], anchorA[1] = r, X
                u = self.vA(r)
                w = 1 - u
            else:
                sa, xa = anchorB
                z = newton_monotone(xiB, self.gB, X, sa, xa,
                                    sa + (X - xa) / self.gB(sa), mpf(0), stol)
                anchorB[0], anchorB[1] = z, X
                w = mp.exp(-z) / 2
                u = 1 - w
            du = 2 * mp.sqrt(self.K(u, w))
            chi = u - X * du / 2
            rows.append((X, u, du, chi))
        return rows


P1_XI = ['0', '0.01', '0.1', '0.25', '0.5', '0.9', '1', '1.1', '1.5', '2', '3', '5', '10']
P1_BETAS = ['-5', '-1', '0', '0.5']


def p1_alphas(bstr):
    if bstr in ('0', '0.5'):
        a = ['crit1e-3', 'crit5e-2']
    else:
        a = ['0.1', '0.5']
    return a + ['1', '3', '10', '100', '1000']


def resolve_alpha_inf(bstr, astr):
    """The exact decimal alpha_inf used: near-critical ones are
    alpha_c(1+1e-3) and 1.05 alpha_c rounded to 25 digits."""
    if not astr.startswith('crit'):
        return astr
    fac = {'crit1e-3': '1.001', 'crit5e-2': '1.05'}[astr]
    with mp.workdps(P_HI + GUARD):
        p = (1 + mpf(bstr)) / 2
        ac = alpha_c_at(p, lambda c: IG(mpf(1), p, c))
        return mp.nstr(ac * mpf(fac), 25)


def task_profile1(bstr, astr):
    t = time.time()
    a_used = resolve_alpha_inf(bstr, astr)
    out = {'alpha_inf': a_used, 'label': astr}
    for d in (P_LO, P_HI):
        with mp.workdps(d + GUARD):
            T = TypeI(mpf(bstr), mpf(a_used))
            if T.K0 <= 0:
                raise RuntimeError("no type I solution: beta=%s alpha_inf=%s"
                                   % (bstr, a_used))
            out[d] = T.solve(P1_XI)
            out['ntaylor%d' % d] = T.ntaylor
    # K: closed form / Taylor vs direct quadrature
    with mp.workdps(P_LO + GUARD):
        T = TypeI(mpf(bstr), mpf(a_used))
        kd = []
        for us in ['0', '0.3', '0.9', '0.99', '0.999', '0.99999', '0.99999999']:
            u = mpf(us)
            w = 1 - u
            kd.append((us, digits(T.K(u, w), T.K_direct(u))))
        # both sides of the Taylor/closed-form switch
        for f in ['0.999', '1.001']:
            w = T.w0 * mpf(f)
            u = 1 - w
            kd.append(('1-%s*w0' % f, digits(T.K(u, w), T.K_direct(u))))
        out['kcheck'] = kd
    out['time'] = time.time() - t
    return ('profile1', bstr, astr), out


def task_ode1(bstr, astr, start):
    """odefun integration of u'' = 2(G(u) - 1).  start = None: from xi = 0
    (integer p only), else (xi0, u0, du0) as decimal strings."""
    t = time.time()
    a_used = resolve_alpha_inf(bstr, astr)
    with mp.workdps(ODE_DPS):
        beta, ai = mpf(bstr), mpf(a_used)
        p = (1 + beta) / 2
        c = 2 * ai
        ip = int(p) if p == int(p) else None
        if ip is not None:
            G = lambda u: u ** (-ip) * mp.exp(c * (u * u - 1))
        else:
            G = lambda u: u ** (-p) * mp.exp(c * (u * u - 1))
        if start is None:
            x0 = mpf(0)
            y0 = [mpf(0), 2 * mp.sqrt(1 - IG(mpf(1), p, c))]
        else:
            x0 = mpf(start[0])
            y0 = [mpf(start[1]), mpf(start[2])]
        sol = mp.odefun(lambda x, y: [y[1], 2 * (G(y[0]) - 1)], x0, y0)
        res = {}
        for X in ['0.5', '1', '1.5', '2']:
            if mpf(X) > x0:
                v = sol(mpf(X))
                res[X] = (v[0], v[1])
    return ('ode1', bstr, astr), dict(res=res, time=time.time() - t,
                                      start=start)


# ---------------------------------------------------------------------------
# driver
# ---------------------------------------------------------------------------

ALPHA_BETAS = [
    '1.000001', '1.00001', '1.0001', '1.001', '1.003', '1.01', '1.02', '1.03',
    '1.05', '1.075', '1.1', '1.15', '1.2', '1.2385', '1.25', '1.3', '1.35',
    '1.4', '1.4142', '1.45', '1.5', '1.55', '1.6', '1.65', '1.7', '1.75',
    '1.8', '1.85', '1.9', '1.95', '2', '2.05', '2.1', '2.15', '2.2', '2.25',
    '2.3', '2.35', '2.385', '2.4', '2.45', '2.5', '2.55', '2.6', '2.65', '2.7',
    '2.7182', '2.75', '2.8', '2.85', '2.9', '2.95', '2.97', '2.98', '2.99',
    '2.997', '2.999', '2.9999', '2.99999', '2.999999']
P2_BETAS = ['1.05', '1.2', '1.5', '2', '2.385', '2.5', '2.8', '2.95']
ODE2_BETAS = P2_BETAS
ODE1_CASES = [('-1', '1'), ('-1', '10'), ('-5', '0.1'), ('-5', '3')]
ODE1_CASES_MID = [('0', '1'), ('0.5', '1'), ('0.5', '10'), ('0', 'crit5e-2')]


def run_task(args):
    kind = args[0]
    try:
        if kind == 'alpha':
            return task_alpha(args[1])
        if kind == 'profile2':
            return task_profile2(args[1])
        if kind == 'ode2':
            return task_ode2(args[1])
        if kind == 'alpha_c':
            return task_alpha_c(args[1])
        if kind == 'profile1':
            return task_profile1(args[1], args[2])
        if kind == 'ode1':
            return task_ode1(*args[1:])
    except Exception as exc:  # report, do not kill the pool
        import traceback
        return (args, {'error': traceback.format_exc()})
    raise ValueError(kind)


def run_pool(tasks, jobs, results):
    if jobs <= 1:
        it = map(run_task, tasks)
        pool = None
    else:
        pool = multiprocessing.Pool(jobs)
        it = pool.imap_unordered(run_task, tasks)
    n = len(tasks)
    for i, (key, out) in enumerate(it):
        results[key] = out
        if 'error' in out:
            log("ERROR in %s:\n%s" % (key, out['error']))
        else:
            log("%3d/%d done %s (%.1fs)" % (i + 1, n, key, out.get('time', 0)))
    if pool is not None:
        pool.close()
        pool.join()


def write_table(name, comments, header, rows):
    path = os.path.join(HERE, name)
    with open(path, 'w') as fh:
        for c in comments:
            fh.write('# ' + c + '\n' if c else '#\n')
        fh.write('# ' + '\t'.join(header) + '\n')
        for r in rows:
            fh.write('\t'.join(r) + '\n')
    log("wrote %s (%d rows)" % (path, len(rows)))


def main():
    jobs = 2
    if '--jobs' in sys.argv:
        jobs = int(sys.argv[sys.argv.index('--jobs') + 1])
    log("mpmath %s, %d worker(s)" % (mp.__version__, jobs))
    results = {}
    if '--only-alpha' in sys.argv:  # regenerate alpha.tsv alone (a few minutes)
        run_pool([('alpha', b) for b in ALPHA_BETAS], jobs, results)
        if [k for k, v in results.items() if 'error' in v]:
            sys.exit(1)
        write_alpha(results)
        return

    # stage 1: everything that does not need another task's output
    tasks = [('profile1', b, a) for b in P1_BETAS for a in p1_alphas(b)]
    tasks.sort(key=lambda t: -float(t[2]) if not t[2].startswith('c') else 0)
    tasks = tasks[:]
    tasks += [('ode2', b) for b in ODE2_BETAS]
    tasks += [('ode1', b, a, None) for b, a in ODE1_CASES]
    tasks += [('profile2', b) for b in P2_BETAS]
    tasks += [('alpha_c', b) for b in AC_BETAS]
    tasks += [('alpha', b) for b in ALPHA_BETAS]
    run_pool(tasks, jobs, results)

    # stage 2: ODE checks of type I started from tabulated xi = 0.5 points
    tasks = []
    for b, a in ODE1_CASES_MID:
        out = results[('profile1', b, a)]
        row = [r for r in out[P_HI] if r[0] == mpf('0.5')][0]
        with mp.workdps(P_HI + GUARD):
            start = ('0.5', mp.nstr(row[1], P_HI + 10), mp.nstr(row[2], P_HI + 10))
        tasks.append(('ode1', b, a, start))
    run_pool(tasks, jobs, results)

    errors = [k for k, v in results.items() if 'error' in v]
    if errors:
        log("FAILED tasks: %s" % errors)
        sys.exit(1)

    write_alpha(results)
    write_profile2(results)
    write_alpha_c(results)
    write_profile1(results)
    log("all done")


def write_alpha(results):
    rows = []
    dprec, dquad = 99, 99
    worst = ''
    for b in ALPHA_BETAS:
        o = results[('alpha', b)]
        with mp.workdps(A_HI + GUARD):
            d1 = digits(o[A_LO], o[A_HI])
            d2 = digits(o['quad'], o[A_HI])
            rows.append((b, fmt(o[A_HI])))
        log("alpha beta=%-9s %s  prec %.1f  quad %.1f  (terms %d, quad evals %d)"
            % (b, fmt(o[A_HI]), d1, d2, o['nterms%d' % A_HI], o['quad_nev']))
        dprec = min(dprec, d1)
        if d2 < dquad:
            dquad, worst = d2, b
    comments = [
        'buckle reference: alpha_beta, the root alpha > 0 of F_beta(2 sqrt(alpha)) = 0,',
        'F_beta(psi) = int_0^inf q^-beta expm1(2 q^2 (psi - q^2)) dq (type II, 1 < beta < 3).',
        'Generated by tests/ref/make_refs.py (mpmath %s).' % mp.__version__,
        'Method: Gamma-function series F = sum_k c_k psi^k, c_k = 2^((2k-1+beta)/4) Gamma((2k+1-beta)/4)/(4 k!),',
        'Newton on psi = 2 sqrt(alpha), at dps %d (printed) and dps %d (each +%d guard digits): min agreement %.1f digits.' % (A_HI, A_LO, GUARD, dprec),
        'Independent check for EVERY row: root of F_beta by direct tanh-sinh quadrature at dps %d+%d' % (QUAD_DPS, GUARD),
        '(pole terms 2 psi/(3-beta) and -Q^(1-beta)/(beta-1) in closed form), secant iteration:',
        'min agreement with the series %.1f digits (worst at beta = %s).' % (dquad, worst),
        'Values: 25 significant digits. beta: alpha is computed at the exact binary value of the',
        'double nearest the printed decimal (what strtod gives the C tests), because alpha_beta is',
        'ill-conditioned in beta near the ends (d ln alpha / d beta ~ 2/(3-beta) and ~ 1/(beta-1)).',
    ]
    write_table('alpha.tsv', comments, ['beta', 'alpha'], rows)


def write_profile2(results):
    rows = []
    dprec, wp = 99, ''
    dpsi0 = 99
    ode = 99
    lines = []
    for b in P2_BETAS:
        o = results[('profile2', b)]
        rh, ih = o[P_HI]
        rl, il = o[P_LO]
        with mp.workdps(P_HI + GUARD):
            for xs, (xh, ph, dh, ch, sh), (xl, pl, dl, cl, sl) in zip(P2_XI, rh, rl):
                for nm, a_, b_ in (('psi', ph, pl), ('dpsi', dh, dl), ('chi', ch, cl), ('sqrt_alpha_chi', sh, sl)):
                    if b_ != 0 or a_ != 0:
                        dd = digits(a_, b_)
                        if dd < dprec:
                            dprec, wp = dd, '%s at beta=%s xi=%s' % (nm, b, xs)
                rows.append((b, xs, fmt(ph), fmt(dh), fmt(ch), fmt(sh)))
            d0 = digits(ih['dpsi0'], ih['dpsi0_H'])
            dpsi0 = min(dpsi0, d0)
            lines.append("psi'(0) beta=%s: %s  (alpha=%s, %d series terms)"
                         % (b, fmt(ih['dpsi0']), fmt(ih['alpha']), ih['nterms']))
            log("profile2 beta=%s psi'(0)=%s E-cancellation %s  F(psi_inf) %s"
                % (b, fmt(ih['dpsi0']), mp.nstr(ih['canc'], 3), mp.nstr(ih['fres'], 3)))
            if ('ode2', b) in results:
                orr = results[('ode2', b)]['res']
                for X, (pv, dv) in orr.items():
                    r = [r for r in rh if r[0] == mpf(X)][0]
                    dd = min(digits(pv, r[1]), digits(dv, r[2]))
                    ode = min(ode, dd)
                    log("  ode2 beta=%s xi=%s psi %s dpsi %s: %.1f digits"
                        % (b, X, fmt(pv), fmt(dv), dd))
    comments = [
        'buckle reference: type II boundary layer, psi\'\' = F_beta(psi), psi(0) = 0, psi(inf) = psi_inf = 2 sqrt(alpha_beta);',
        'chi = (psi/2 - delta xi psi\')/sqrt(alpha_beta), delta = (3-beta)/8; sqrt_alpha_chi = sqrt(alpha_beta) chi.',
        'Generated by tests/ref/make_refs.py (mpmath %s).' % mp.__version__,
        'Method: energy integral xi(psi) = int_0^psi dp/sqrt(2[H(p)-H(psi_inf)]), H\' = F_beta (Gamma series),',
        '2[H(p)-H(psi_inf)] = y^2 E(y), y = psi_inf - p, E from the Taylor shift of the series about psi_inf;',
        'integrated in z = -log y (tanh-sinh), inverted by safeguarded Newton for each xi.',
        'Checks: dps %d (printed) vs dps %d (each +%d guard digits): min agreement %.1f digits over psi, dpsi, chi (%s);' % (P_HI, P_LO, GUARD, dprec, wp),
        "psi'(0) = psi_inf sqrt(E(psi_inf)) vs sqrt(-2 H(psi_inf)): %.1f digits;" % dpsi0,
        'independent mpmath.odefun (Taylor) integration of the ODE from xi = 0 (dps %d), beta = %s,' % (ODE_DPS, ', '.join(ODE2_BETAS)),
        'xi = 0.5, 1, 2, 3: min agreement %.1f digits in psi and dpsi.' % ode,
        'The xi = 0 row of each beta gives psi\'(0) = sqrt(-2 H(psi_inf)) in the dpsi column:',
    ] + lines + ['Values: 25 significant digits. beta and xi are exact as printed.']
    write_table('profile2.tsv', comments,
                ['beta', 'xi', 'psi', 'dpsi', 'chi', 'sqrt_alpha_chi'], rows)


def write_alpha_c(results):
    rows = []
    dprec, dq = 99, 99
    for b in AC_BETAS:
        o = results[('alpha_c', b)]
        with mp.workdps(P_HI + GUARD):
            dprec = min(dprec, digits(o[P_LO], o[P_HI]))
            dq = min(dq, digits(o['quad'], o[P_HI]))
            rows.append((b, fmt(o[P_HI])))
            log("alpha_c beta=%s %s" % (b, fmt(o[P_HI])))
    comments = [
        'buckle reference: type I existence bound alpha_c(beta): a profile exists iff alpha_inf > alpha_c,',
        'where K(0) = 1 - int_0^1 v^-p exp(2 alpha_inf (v^2-1)) dv = 0, p = (1+beta)/2 (-1 < beta < 1).',
        'Generated by tests/ref/make_refs.py (mpmath %s).' % mp.__version__,
        'Method: closed form int_0^1 G = 1F1(1; (3-p)/2; -c)/(1-p), c = 2 alpha_inf, Illinois root in c.',
        'Checks: dps %d (printed) vs %d (each +%d guard digits): %.1f digits; root with the integral by quadrature' % (P_HI, P_LO, GUARD, dprec),
        'in r = v^(1-p) (dps %d): %.1f digits.' % (P_LO, dq),
        'Values: 25 significant digits.',
    ]
    write_table('alpha_c.tsv', comments, ['beta', 'alpha_c'], rows)


def write_profile1(results):
    rows = []
    dprec, wp = 99, ''
    kmin = 99
    ode = 99
    odelines = []
    for b in P1_BETAS:
        for a in p1_alphas(b):
            o = results[('profile1', b, a)]
            with mp.workdps(P_HI + GUARD):
                for xs, (xh, uh, dh, ch), (xl, ul, dl, cl) in zip(P1_XI, o[P_HI], o[P_LO]):
                    for nm, a_, b_ in (('u', uh, ul), ('du', dh, dl), ('chi', ch, cl)):
                        if a_ != 0 or b_ != 0:
                            dd = digits(a_, b_)
                            if dd < dprec:
                                dprec, wp = dd, '%s at beta=%s alpha_inf=%s xi=%s' % (nm, b, o['alpha_inf'], xs)
                    rows.append((b, o['alpha_inf'], xs, fmt(uh), fmt(dh), fmt(ch)))
                km = min(d for _, d in o['kcheck'])
                kmin = min(kmin, km)
                log("profile1 beta=%s alpha_inf=%s: K check %.1f digits, taylor terms %d"
                    % (b, o['alpha_inf'], km, o['ntaylor%d' % P_HI]))
                for key in [('ode1', b, a)]:
                    if key in results:
                        orr = results[key]
                        worst = 99
                        for X, (uv, dv) in orr['res'].items():
                            r = [r for r in o[P_HI] if r[0] == mpf(X)][0]
                            dd = min(digits(uv, r[1]), digits(dv, r[2]))
                            worst = min(worst, dd)
                        ode = min(ode, worst)
                        frm = 'xi=0' if orr['start'] is None else 'xi=0.5'
                        odelines.append('beta=%s alpha_inf=%s from %s: %.1f' % (b, o['alpha_inf'], frm, worst))
                        log("  ode1 %s" % odelines[-1])
    comments = [
        'buckle reference: type I boundary layer (corrected sign and exponent, DESIGN.md 1.5):',
        '(1/2) u\'\' = u^-p exp(2 alpha_inf (u^2-1)) - 1, u(0) = 0, u(inf) = 1, p = (1+beta)/2; chi = u - (xi/2) u\'.',
        'Generated by tests/ref/make_refs.py (mpmath %s).' % mp.__version__,
        'Method: energy integral u\'^2 = 4 K(u), K(u) = (1-u) - int_u^1 G, closed form with 1F1 (Taylor series in 1-u',
        'near u = 1); xi(u) = int_0^u dv/(2 sqrt K) by tanh-sinh in r = v^(1-p) and z = -log(2(1-v)),',
        'inverted by safeguarded Newton.  Near-critical alpha_inf = alpha_c (1+1e-3) and 1.05 alpha_c, rounded',
        'to 25 digits; the printed alpha_inf is the exact value used.  The xi = 0 row gives u\'(0) = 2 sqrt(K(0)).',
        'Checks: dps %d (printed) vs %d (each +%d guard digits): min agreement %.1f digits over u, du, chi' % (P_HI, P_LO, GUARD, dprec),
        '(worst: %s);' % wp,
        'K (closed form/Taylor) vs direct quadrature of -expm1(c(v^2-1) - p log v) at u = 0 ... 1-1e-8 and on',
        'both sides of the Taylor switch, all cases: min %.1f digits;' % kmin,
        'mpmath.odefun (Taylor) integration of the ODE (dps %d), min digits in u and du at xi = 0.5, 1, 1.5, 2:' % ODE_DPS,
    ] + ['  ' + l for l in odelines] + [
        'Values: 25 significant digits. beta, alpha_inf and xi are exact as printed.',
    ]
    write_table('profile1.tsv', comments,
                ['beta', 'alpha_inf', 'xi', 'u', 'du', 'chi'], rows)


if __name__ == '__main__':
    main()
