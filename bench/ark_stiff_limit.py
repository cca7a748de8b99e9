#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The ARK pairs of src/core/sim/sim_ark.c in the stiff limit.

A grid-scale mode is stiff for the implicit part (z_I = h lambda_I -> -inf)
while the explicit part acts on it with a rate lambda_E,j that may differ
from stage to stage: F_E = B(phi(Y_j) - phi_ref,j) Y_j, and the mismatch
phi(Y_j) - phi_ref,j differs per stage.  To first order in z_E the step's
amplification is then

    R = sum_j w_j Y_j z_E,j,    w_j = b_j - aE_sj,

with Y_j the implicit stage values' stiff limit (Y_1 = 1, Y_i = -sum_j<i
aI_ij Y_j / gamma).  With one z_E for all stages the sum vanishes for both
pairs; with a stage-dependent one it does not.  The script prints, from the
tableaus as sim_ark.c has them (one home for the coefficients):

  - Y_j, w_j and w_j Y_j per stage;
  - sum_j w_j c_j Y_j: the next order, for an explicit rate lambda_E (1 +
    c_j h mu) that drifts with the stage time c_j h, R = h^2 lambda_E mu
    times this sum;
  - R(-inf) of the end method and of the embedded one (the error estimate's
    sensitivity to stiff content of y_n: the embedded methods are not
    L-stable);
  - with --mismatch H M PHI D2 .. Ds: the largest |R| over the grid modes
    of a hinged rod of M intervals (L = 1) for step H, mean tension PHI
    and the stages' mean mismatches D2 .. Ds (stage 1's is 0), the
    uniform-mismatch model of docs/SIMULATION.md ("Speed").

With --check it asserts the facts docs/SIMULATION.md quotes (ctest
ark_stiff_limit): both end methods damp a stiff mode to zero, the embedded
ones leave -0.15 (ARK4) and 0.25 (ARK5), ARK5's first-order coupling
sits on stage 2 alone (w_2 Y_2 = 0.6144, zero from stage 3 on), and the
drift sums are 0.0500 (ARK4) and 0.2731 (ARK5).

Usage: bench/ark_stiff_limit.py [--pair ARK4|ARK5] [--mismatch H M PHI D2 ..]
       bench/ark_stiff_limit.py --check
"""
import math
import os
import re
import sys

SRC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src", "core", "sim",
                   "sim_ark.c")
PAIRS = {"ARK4": ("AE4", "AI4", "BH4"), "ARK5": ("AE5", "AI5", "BH5")}


def c_array(src, name):
    """The numbers of `static const double NAME[..] = {..};` in order."""
    m = re.search(r"static const double " + name + r"(\[\d+\])+ = \{(.*?)\};", src, re.S)
    if m is None:
        sys.exit("ark_stiff_limit: %s not found in %s" % (name, SRC))
    body = m.group(2).replace("G5", "(2.0 / 9.0)").replace("{", " ").replace("}", " ")
    return [quotient(item) for item in body.split(",") if item.strip()]


def quotient(text):
    """a number or a quotient of two, as the tableaus write them"""
    parts = text.replace("(", " ").replace(")", " ").split("/")
    if len(parts) > 2:
        sys.exit("ark_stiff_limit: cannot read %r" % text)
    return float(parts[0]) / (float(parts[1]) if len(parts) == 2 else 1.0)


def tableau(src, pair):
    ae_name, ai_name, bh_name = PAIRS[pair]
    ae, ai, bh = c_array(src, ae_name), c_array(src, ai_name), c_array(src, bh_name)
    s = len(bh)
    AE = [ae[i * s:(i + 1) * s] for i in range(s)]
    AI = [ai[i * s:(i + 1) * s] for i in range(s)]
    return AE, AI, AI[s - 1][:], bh  # stiffly accurate: b is A_I's last row


def amplification(AE, AI, b, zi, ze):
    """R of the scalar test problem y' = lambda_I y + lambda_E,j y, stage
    j's explicit rate ze[j] (the tableaus are lower triangular)."""
    s, Y = len(b), []
    for i in range(s):
        acc = 1.0 + sum((ze[j] * AE[i][j] + zi * AI[i][j]) * Y[j] for j in range(i))
        Y.append(acc / (1.0 - zi * AI[i][i]))
    return 1.0 + sum(b[j] * (ze[j] + zi) * Y[j] for j in range(s))


def stiff_facts(AE, AI, b, bh):
    """The stiff limit's quantities that report prints and check asserts:
    Y_j, w_j, w_j Y_j, the drift sum, R(-inf) of the end and embedded."""
    s, gam = len(b), AI[1][1]
    Y = [1.0]
    for i in range(1, s):
        Y.append(-sum(AI[i][j] * Y[j] for j in range(i)) / gam)
    w = [b[j] - AE[s - 1][j] for j in range(s)]
    wy = [w[j] * Y[j] for j in range(s)]
    c = [sum(row) for row in AI]
    zi, zero = -1e12, [0.0] * s
    return {"Y": Y, "w": w, "wy": wy, "drift": sum(wy[j] * c[j] for j in range(s)),
            "r_end": amplification(AE, AI, b, zi, zero),
            "r_emb": amplification(AE, AI, bh, zi, zero)}


def report(pair, AE, AI, b, bh):
    f = stiff_facts(AE, AI, b, bh)
    fmt = lambda v: " ".join("%8.4f" % x for x in v)
    print("%s: %d stages, gamma %.6g" % (pair, len(b), AI[1][1]))
    print("  Y_j (stiff limit)  " + fmt(f["Y"]))
    print("  w_j = b_j - aE_sj  " + fmt(f["w"]))
    print("  w_j Y_j            " + fmt(f["wy"]))
    print("  sum_j w_j c_j Y_j  %8.4f  (an explicit rate that drifts with the stage time)"
          % f["drift"])
    print("  R(-inf): end %.3g, embedded %.4g" % (f["r_end"], f["r_emb"]))


def worst_mode(AE, AI, b, h, M, phi, mismatch):
    """max |R| over the sine modes k = 1 .. M-1 of the hinged grid, L = 1"""
    ds, best = 1.0 / M, (0.0, 0)
    for k in range(1, M):
        lam2 = 4.0 / ds ** 2 * math.sin(math.pi * k / (2 * M)) ** 2
        zi = h * (-lam2 * lam2 + phi * lam2)
        ze = [h * d * lam2 for d in mismatch]
        best = max(best, (abs(amplification(AE, AI, b, zi, ze)), k))
    return best


def check(src):
    """the documented stiff-limit facts; exit status 1 if one fails"""
    failed, total = 0, 0
    expect = {"ARK4": (-0.15, None, 0.0500), "ARK5": (0.25, 0.6144, 0.2731)}
    for pair, (rhat, w2, drift) in expect.items():
        f = stiff_facts(*tableau(src, pair))
        wy = f["wy"]
        rows = [("end R(-inf) = 0", abs(f["r_end"]) < 1e-9),
                ("embedded R(-inf) = %g" % rhat, abs(f["r_emb"] - rhat) < 1e-3),
                ("sum_j w_j Y_j = 0", abs(sum(wy)) < 1e-12),
                ("sum_j w_j c_j Y_j = %g" % drift, abs(f["drift"] - drift) < 1e-4)]
        if w2 is not None:
            rows.append(("w_2 Y_2 = %g" % w2, abs(wy[1] - w2) < 1e-4))
            rows.append(("w_j Y_j = 0 from stage 3", max(abs(x) for x in wy[2:]) < 1e-12))
        for what, ok in rows:
            print("%s %s: %s" % ("PASS" if ok else "FAIL", pair, what))
            failed += not ok
            total += 1
    print("%d of %d checks failed" % (failed, total))
    return 1 if failed or total != 10 else 0


def main(argv):
    src = open(SRC).read()
    if argv == ["--check"]:
        sys.exit(check(src))
    pairs = list(PAIRS)
    if len(argv) > 1 and argv[0] == "--pair":
        pairs, argv = [argv[1]], argv[2:]
    for pair in pairs:
        AE, AI, b, bh = tableau(src, pair)
        report(pair, AE, AI, b, bh)
        if argv and argv[0] == "--mismatch":
            h, M, phi = float(argv[1]), int(argv[2]), float(argv[3])
            mism = [0.0] + [float(x) for x in argv[4:]]
            if len(mism) != len(b):
                sys.exit("ark_stiff_limit: %s needs %d mismatches D2 .. Ds" % (pair, len(b) - 1))
            r, k = worst_mode(AE, AI, b, h, M, phi, mism)
            print("  h %.4g, M %d: largest |R| %.3g at mode k = %d" % (h, M, r, k))


if __name__ == "__main__":
    main(sys.argv[1:])
