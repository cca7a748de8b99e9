/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle/confined.h — the confined rod: a section of length l = 1 between
 * immobile walls, discrete modes q_n = n pi (paper Sec. lin, DESIGN 1.2).
 *
 * Units (reduced, as the wire): l = 1, phi_1 = (pi/l)^2 = pi^2, tau_0 = l^4 = 1.
 *
 * A mode carrying stored length eps0_n at tau = 0 carries (Eqs. greens_fct,
 * amplific-fac)
 *
 *     eps_n(tau) = eps0_n A(q_n, tau),   A = exp[2 q_n^2 (Phi - q_n^2 tau)],
 *
 * and conservation of stored length (Eq. force-cond-mode-space),
 *
 *     sum_n eps0_n [A(q_n, tau) - 1] = 0,                                  (1)
 *
 * fixes the time-integrated tension Phi(tau) at every tau independently:
 * the left side increases strictly with Phi.  From d/dtau sum eps_n = 0,
 *
 *     phi = sum_n eps_n q_n^4 / sum_n eps_n q_n^2                          (2)
 *
 * exactly (a ratio of two positive sums, no differencing).  Observables:
 * Phi, phi, phi/phi_1, Q = sqrt(Phi / (2 tau)) (Eq. characteristic-wnumber),
 * alpha = tau Q^4 (Eq. alpha-def), w^2 = 2 sum_n eps_n / q_n^2 (Eq. golubo1)
 * and the dominant mode n* = argmax_n eps_n (Eq. spa-2: phi ~ q_{n*}^2 on
 * the staircase).
 *
 * Normalisation: only the shape of eps0 matters for Phi and phi; libbuckle
 * works with the fractions eps0_n / sum_m eps0_m.  Results are therefore
 * independent of the overall scale of the spectrum, and w^2 is reported per
 * unit total stored length: w2 = 2 sum_n (eps_n / eps0) / q_n^2 with
 * eps0 = sum_n eps0_n (multiply by the physical eps0 for the paper's w^2).
 *
 * Spectra (modes n = 1 .. floor(N), 1 <= N <= 1e300, N real):
 *   flat    eps0_n = 1                               (Figs. bow-wave, force-time)
 *   power   eps0_n = n^-beta, any finite real beta   (Eq. self-affine-inicond)
 *   peaked  eps0_n = exp(-(n - n0)^2 / (2 w^2)), w > 0, n0 finite
 *
 * Method (per tau, DESIGN 1.2).  Equation (1) is solved in the form
 *     log sum_{n in W} eps0_n A_n = log(sum_n eps0_n)
 * (a log-sum-exp), where the live window W holds the modes whose share of
 * the stored length is not negligible; the modes outside carry less than a
 * bound e^-T that is part of the error estimate, and the total
 * sum_n eps0_n -- whose decayed part is the "closed-form tail", each
 * decayed mode contributing -eps0_n to (1) -- is a closed form: a count
 * (flat), Hurwitz zeta differences (GSL gsl_sf_hzeta_e) or an
 * Euler-Maclaurin expansion valid for any beta and N up to 1e300 (power),
 * erfc differences (peaked).  Where the log-sum-exp form would lose
 * Phi - pi^2 tau (tiny exponents: tau << tau_N = N^-4, or most of the
 * stored length in mode 1) the residual is evaluated instead in the linear
 * form sum_W eps0_n expm1(log A_n) + sum_dropped, the dropped modes taken
 * in closed form (their weights, and their moments n^2 .. n^8 where
 * |log A| <= 1), which keeps Phi accurate down to tau = 1e-300.
 * The window is found for the stored length itself and for the weight
 * 1/q^2 of w^2 (low modes count more there), and the union is summed.
 * Over the window each range of modes is summed either
 *   - directly, term by term in log space (compensated summation), or
 *   - in the continuum limit, Eq. continuumlimit: the integral over n by
 *     Gauss-Legendre panels (GSL gsl_integration_glfixed), plus the
 *     trapezoid ends and Euler-Maclaurin corrections
 *     sum_k B_2k/(2k)! [f^(2k-1)(b) - f^(2k-1)(a)], with the remainder
 *     bounded by 2 zeta(2p)/(2 pi)^2p int |f^(2p)|;
 * the continuum is used where its error bound meets the tolerance and it is
 * cheaper than the direct sum (typically windows wider than a few hundred
 * modes), so N = 1e300 costs about what N = 100 does.  Its panels and
 * Euler-Maclaurin order are always designed for a relative error of 2e-14
 * or less, whatever tol (they cost little next to the direct sum they
 * replace, and a loose design would leave its bounds orders of magnitude
 * above the true error); tol sets the live window.  Window, shift and
 * panels are laid out at the upper bracket; when that leaves the
 * tolerance unmet and the root lies far from it, they are laid out again
 * at the root and the root solved once more.  The root in Phi is
 * found by Newton's method (GSL gsl_root_fdfsolver_newton) started from an
 * upper bound -- the left side of (1) is convex in Phi, so the iterates
 * decrease monotonically to the root -- with GSL's Brent method
 * (gsl_root_fsolver_brent) on the bracket as the fallback.  Bracket:
 *     pi^2 tau <= Phi <= min_n [q_n^2 tau + ln(sum eps0 / eps0_n) / (2 q_n^2)]
 * (a single mode n reaches the total), and the Jensen bound
 * Phi <= tau <q^4>/<q^2>.  Phi is carried as Phi - pi^2 tau, so that
 * tau = 1e300 keeps its digits.
 *
 * Error estimates are absolute (bk_value.err) and include: the residual of
 * the root, rounding in the exponents (their absolute error, ~ eps |2 q^2
 * Phi|, is the conditioning of the problem), the summation rounding, the
 * quadrature estimate, the Euler-Maclaurin remainder bound and the
 * neglected modes (bounded at the root: their largest term, the tangent's
 * geometric series on concave upper tails, or the closed-form moment of
 * their weights times the largest amplification).  No NaN or Inf is ever stored.
 *
 * A bk_confined is not thread-safe: use one per thread.
 */
#ifndef BUCKLE_CONFINED_H
#define BUCKLE_CONFINED_H

#include <stddef.h>

#include "buckle/status.h"

#ifdef __cplusplus
extern "C" {
#endif

enum bk_spectrum_kind {
    BK_SPECTRUM_FLAT = 0, /* eps0_n = 1                           */
    BK_SPECTRUM_POWER,    /* eps0_n = n^-beta                     */
    BK_SPECTRUM_PEAKED    /* eps0_n = exp(-(n - n0)^2 / (2 w^2))  */
};

/* Initial spectrum.  Fields not used by `kind` are ignored. */
typedef struct bk_spectrum {
    enum bk_spectrum_kind kind;
    double N;    /* modes n = 1 .. floor(N); 1 <= N <= 1e300            */
    double beta; /* power: any finite beta                               */
    double n0;   /* peaked: centre (any finite value; the cut is 1..N)   */
    double w;    /* peaked: width, > 0                                   */
} bk_spectrum;

/* "flat", "power", "peaked". */
BK_API const char *bk_spectrum_name(enum bk_spectrum_kind kind);

#define BK_CONFINED_TAU_MIN 1e-300
#define BK_CONFINED_TAU_MAX 1e300
#define BK_CONFINED_N_MAX 1e300
/* Mode indices above 2^53 are not exactly representable in double: a
 * dominant mode above it is the nearest double to the true index. */
#define BK_CONFINED_EXACT_INDEX 9007199254740992.0

/* Method bits of a solved point. */
#define BK_CONFINED_DIRECT 1u    /* some modes summed term by term       */
#define BK_CONFINED_CONTINUUM 2u /* some modes in the continuum limit    */
#define BK_CONFINED_LINEAR 4u    /* residual in expm1 form (tau << tau_N) */

typedef struct bk_confined_point {
    double tau;
    bk_value Phi;            /* int_0^tau phi                                  */
    bk_value phi;            /* tension, Eq. (2), length^-2                     */
    bk_value phi_over_phi1;  /* phi / pi^2                                      */
    bk_value Q;              /* sqrt(Phi / (2 tau))                            */
    bk_value alpha;          /* tau Q^4 = Phi^2 / (4 tau)                       */
    bk_value w2;             /* 2 sum (eps_n / eps0) / q_n^2                    */
    double dominant_mode;    /* argmax_n eps_n (integer-valued)                 */
    double dominant_err;     /* 0, or |n1 - n2| when two modes tie within the error */
    double live_lo, live_hi; /* lowest and highest mode summed                 */
    double live_modes;       /* modes in the window (direct + continuum)        */
    unsigned method;         /* BK_CONFINED_* bits                              */
    double rel_err;          /* largest relative error estimate of the above    */
} bk_confined_point;

typedef struct bk_confined bk_confined;

/* Workspace for one spectrum: validates it, computes ln sum eps0_n (closed
 * forms) and the Jensen bound, allocates the quadrature tables, the solver's
 * state and a cache of the log weights of the first 65536 modes (power,
 * peaked): the solve, history and modes calls allocate nothing.  One
 * workspace serves one thread at a time.
 * Statuses: BK_EINVAL (N, beta, n0 or w not finite, N < 1, w <= 0, unknown
 * kind); BK_EDOM (N > 1e300; |beta| > 1e4, where the spectrum is a single
 * mode to double precision; a peak beyond mode 2^53 narrower than 1000
 * spacings of doubles there, which cannot be resolved); BK_ENOMEM.
 * Returns NULL on failure. */
BK_API bk_confined *bk_confined_alloc(const bk_spectrum *spec, bk_error *err) BK_WUR;

/* NULL-safe. */
BK_API void bk_confined_free(bk_confined *c);

/* The validated spectrum, floor(N), and ln sum_n eps0_n (for flat: ln floor(N)). */
BK_API const bk_spectrum *bk_confined_spectrum(const bk_confined *c);
BK_API double bk_confined_mode_count(const bk_confined *c);
BK_API double bk_confined_log_total(const bk_confined *c);

/* Solve (1) at one tau and fill *out.  tol: relative accuracy asked of every
 * field of *out (BK_TOL_MIN <= tol <= BK_TOL_MAX).
 * Domain: 1e-300 <= tau <= 1e300.
 * Statuses: BK_EINVAL (tau not a positive number, bad tol); BK_EDOM (tau
 * outside the domain; a window that needs the direct sum beyond mode 2^53
 * or more than 2^22 direct terms while the continuum limit cannot meet tol);
 * BK_ETOL (the error estimate exceeds tol: *out is filled, rel_err says how
 * far it got; also when BK_CONFINED_DIRECT is switched off and the continuum
 * limit cannot meet tol); BK_EMAXITER (root not converged); BK_ERANGE (a
 * result not representable in double, or the upper bracket failed: an
 * internal error); BK_ECANCELED (the calling thread's interrupt hook,
 * status.h).  No allocation: the workspace holds the solver's state. */
BK_API enum bk_status bk_confined_solve(bk_confined *c, double tau, double tol,
                                        bk_confined_point *out, bk_error *err) BK_WUR;

/* bk_confined_solve at tau[0..n-1].  Stops at the first failure; the message
 * names that tau.  out[] must hold n points.
 * Statuses: those of bk_confined_solve. */
BK_API enum bk_status bk_confined_history(bk_confined *c, const double *tau, size_t n, double tol,
                                          bk_confined_point *out, bk_error *err) BK_WUR;

/* The spectrum at one tau (Fig. bow-wave): for the modes that carry stored
 * length -- eps_n >= rel_min * max_m eps_m, 1e-300 <= rel_min <= 1 -- the
 * mode index n[], q[] = n pi, eps[] = eps_n(tau) / eps0 (fraction of the
 * total stored length, sum = 1 over all modes), eps0[] = eps0_n / eps0 and
 * log_A[] = ln(eps_n(tau) / eps0_n).  Any output array may be NULL.
 * At most max_rows rows (1 <= max_rows); when more modes carry stored
 * length they are sampled with a uniform stride in n (info->stride > 1),
 * always including the first and last mode of each carrying range.
 * Statuses: as bk_confined_solve; BK_EINVAL for bad rel_min or max_rows. */
typedef struct bk_confined_modes_info {
    bk_confined_point point; /* the solved point at tau                    */
    double carrying;         /* modes with eps_n >= rel_min max eps         */
    double stride;           /* 1 if every carrying mode is listed          */
    size_t rows;             /* rows written                               */
} bk_confined_modes_info;

BK_API enum bk_status bk_confined_modes(bk_confined *c, double tau, double tol, double rel_min,
                                        size_t max_rows, double *n, double *q, double *eps,
                                        double *eps0, double *log_A, bk_confined_modes_info *info,
                                        bk_error *err) BK_WUR;

/* Diagnostics for tests and benchmarks: restrict the summation methods to
 * the BK_CONFINED_DIRECT / BK_CONFINED_CONTINUUM bits in `allowed` (0 or 3
 * restores the automatic choice).  With one method forbidden, cases it is
 * needed for fail with BK_EDOM or BK_ETOL.  Counters: root iterations and
 * exponentials evaluated since alloc. */
BK_API void bk_confined_set_methods(bk_confined *c, unsigned allowed);
BK_API void bk_confined_counters(const bk_confined *c, size_t *iterations, size_t *exps);

#ifdef __cplusplus
}
#endif
#endif
