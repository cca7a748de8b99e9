#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# ref_free_modes.py -- reference values for test_sim_modes.c (mpmath, 30 digits):
# the free rod's bending modes W_n(u) = cosh(x u) + cos(x u) - sigma (sinh(x u) + sin(x u))
# on 0 <= u <= 1, x = k_n L the n-th positive root of cos x cosh x = 1,
# sigma = (cosh x - cos x)/(sinh x - sin x); int W^2 du = 1 (printed as a check)
# and g_n = int W'^2 du / x^2, the stored length of W_n over its bulk
# (plane-wave) share: g_n - 1 -> 6/x.  Also W_1(1/3) for the synthesis check.
import mpmath as mp

mp.mp.dps = 30
for n in range(1, 9):
    x = mp.findroot(lambda y: mp.cos(y) - 1 / mp.cosh(y), (n + 0.5) * mp.pi)
    s = (mp.cosh(x) - mp.cos(x)) / (mp.sinh(x) - mp.sin(x))
    W = lambda u: mp.cosh(x * u) + mp.cos(x * u) - s * (mp.sinh(x * u) + mp.sin(x * u))
    Wp = lambda u: x * (mp.sinh(x * u) - mp.sin(x * u) - s * (mp.cosh(x * u) + mp.cos(x * u)))
    pts = [mp.mpf(i) / 8 for i in range(9)]
    I0 = mp.quad(lambda u: W(u) ** 2, pts)
    I1 = mp.quad(lambda u: Wp(u) ** 2, pts)
    print(n, mp.nstr(x, 17), mp.nstr(I0, 17), mp.nstr(I1 / x**2, 17),
          mp.nstr(W(mp.mpf(1) / 3), 17))
