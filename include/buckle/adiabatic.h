/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle/adiabatic.h — the general adiabatic solver for a free rod of finite
 * length (paper Sec. adiabatic_approximation; DESIGN 1.6).
 *
 * Equation (Eq. classical-mech-ode-for-Phi), reduced units (DESIGN 1):
 *
 *     Phi''(s) = zeta I(Phi, tau),   0 <= s <= L,   Phi(0) = Phi(L) = 0,
 *     I(Phi, tau) = int eps0(q) [exp(2 q^2 (Phi - q^2 tau)) - 1] dq,
 *
 * zeta = zeta_par/zeta_perp = 1/2, Phi(s, tau) = int_0^tau phi the
 * time-integrated coarse-grained tension, phi = dPhi/dtau (Eq.
 * extract-tension1).  I is the stored-length release Delta eps_l (Eq.
 * locally-stored-length); I(., tau) increases with Phi and has one root, the
 * bulk value Phi_b (the confined-rod constraint, Eq. constr-continuum).
 *
 * Method (DESIGN 1.4, Eq. newton): the solution is symmetric about s = L/2,
 * where Phi' = 0 and Phi = Phi_m <= Phi_b (Phi_b - Phi_m -> 0 exponentially
 * for L >> lambda).  The energy integral Phi'^2 = 2 [V(Phi) - V(Phi_m)],
 * V' = zeta I, gives s(Phi) by one quadrature.  The quadrature variable is
 * sigma with Phi = Phi_m - t^2, t = t_c sinh(sigma), t_c^2 = 2 g / V''(Phi_m),
 * g = -V'(Phi_m): the turning point (a square-root singularity in Phi) and
 * the near-logarithmic growth when g -> 0 both become smooth, O(1)
 * integrands, which adaptive piecewise-Chebyshev panels (GSL gsl_cheb_*, the
 * quadrature of the boundary-layer solvers) integrate.  Phi_m follows from
 * s(Phi_m) = L/2 (a 1-D root in ln[(Phi_b - Phi_m)/Phi_m]).  Everything is
 * done in the similarity variables psi = Phi/sqrt(tau), x = s/ell,
 * ell^2 = sqrt(tau)/(zeta eps_s), where F(psi) = I/eps_s and eps_s is the
 * spectrum's amplitude at q ~ tau^(-1/4), so no overflow occurs for tau
 * anywhere in [1e-300, 1e300].  F and the energy are series of moments,
 *     F(psi) = C_0 + sum_{k>=1} C_k psi^k,
 *     C_k = 2^k/k! int eps0(q) q^2k exp(-2 q^4 tau) dq / eps_s (scaled),
 * written (as in boundary.h) as sums of positive terms: no cancellation near
 * the turning point or the bulk value.  When every live mode has relaxed
 * (F' underflows on [0, Phi_m]) the tension-free release Phi'' = zeta I(0, tau)
 * holds to double precision and its parabola is used as it is.
 *
 * The tension phi = dPhi/dtau is differentiated analytically: with s fixed
 * and the profile parametrised from the end, the tau-derivatives of the
 * energy quadrature at fixed t are again quadratures (of dV/dtau and of the
 * sensitivity to Phi_m), and d(Phi_b - Phi_m)/dtau follows from
 * d s(Phi_m)/dtau = 0 (the midpoint stays at L/2).  No finite difference is
 * taken anywhere.
 *
 * Spectra eps0(q) (struct bk_eps0):
 *   power    eps0 = Lambda^(1-beta) q^-beta (Eq. self-affine-inicond) on
 *            qmin <= q <= qmax.  Without cutoffs the moments are the
 *            Gamma-function series of F_beta (similarity.h; 1 < beta < 3).
 *            With cutoffs, t = 2 q^4 tau turns every moment into an
 *            incomplete Gamma function (GSL gsl_sf_gamma_inc_P/_Q/_e),
 *                int_a^b q^(2k-beta) e^(-2 q^4 tau) dq
 *                    = (1/4) (2 tau)^(-s_k) int_{2 a^4 tau}^{2 b^4 tau} t^(s_k - 1) e^-t dt,
 *                s_k = (2k + 1 - beta)/4,
 *            and C_0 = int q^-beta expm1(-2 q^4 tau) dq is summed as its
 *            power series for 2 q^4 tau <= 1 and as Gamma(s_0, .) plus an
 *            elementary term above (no pole cancellation at beta -> 1).
 *            beta <= 1 needs qmax (type I: the stored length sits at the
 *            cutoff); beta >= 3 needs qmin (then the lowest modes dominate);
 *            beta < 5.
 *   thermal  beta = 2, Lambda = pi lp (3D: two transverse components) or
 *            2 pi lp (2D), lp = kappa/(kB T): equipartition (units.h; the
 *            paper's "2 Lambda/pi is the persistence length" is off by a factor
 *            2, docs/PAPER-ERRATA.md), optional cutoffs as for power.
 *   table    eps0 given at n >= 2 points q_i (increasing, > 0) with values
 *            eps_i > 0, interpolated in log-log (GSL gsl_interp_steffen,
 *            monotone; linear for n = 2), zero outside [q_1, q_n].  Moments
 *            by composite Gauss-Legendre quadrature (GSL
 *            gsl_integration_glfixed) in ln q, with the error estimated from
 *            a second rule of half the order.
 *   modes    BK_EPS0_FREE replaces the integral over q by the sum over the
 *            bending eigenmodes of the free rod, q_n = k_n with
 *            cos(k_n L) cosh(k_n L) = 1, k_n L = 4.7300407448627, 7.8532046240958,
 *            ... -> (n + 1/2) pi (bk_free_mode_k), weight pi/L (the mode
 *            density; power and thermal only): the discreteness of a finite
 *            free rod, which the continuum leaves out.  BK_EPS0_DISCRETE sums
 *            over the hinged modes q_n = n pi / L instead (the confined rod's,
 *            kept for comparison).  Sums over at most BK_ADIABATIC_MODES_MAX
 *            modes; beyond, BK_EDOM says the continuum applies.
 *
 * Friction anisotropy: zeta = zeta_par/zeta_perp is the spectrum's member
 * zeta_hat (0: BK_ZETA_HAT = 1/2).  It is not a property of eps0 but of the
 * rod in its solvent (units.h); it travels with the spectrum because every
 * solver that takes one needs it: Phi'' = zeta I, lambda ~ zeta^(-1/2),
 * delta R = 2 Phi'(0)/zeta, delta R_G ~ 1/zeta (Eq. dtrg2).  The bulk values
 * do not depend on it.
 *
 * Tolerance: tol (BK_TOL_MIN .. BK_TOL_MAX) is relative to the mid-rod
 * values, |dPhi| <= tol Phi(L/2), |dphi| <= tol phi(L/2), and relative for
 * the scalar observables.  Every result comes with an error estimate; a
 * case that cannot meet tol returns BK_ETOL, never a NaN or an Inf.
 *
 * Paper misprints (docs/PAPER-ERRATA.md; Delta eps = eps(tau) - eps(0) < 0
 * where length is released, Eq. coarse-graining):
 *   del-r-exact   prints delta R_par = 2 int Delta eps ds, whose integrand
 *                 [e^(2q^2(Phi - q^2 tau)) - 1] is Delta eps itself: negative.
 *                 Used: delta R_par = -int_0^L Delta eps ds = -int I ds
 *                 = 2 Phi'(0)/zeta (R_par = L - r_par(L) + r_par(0)); for the
 *                 similarity solution 2 eps_s lambda_beta psi'(0).
 *   del-r-exact2  the same sign in its first line; its integrand
 *                 {1 - psi^-p e^(2 alpha (psi^2 - 1))} is right only because
 *                 it copies the (mis-signed) right-hand side of Eq.
 *                 eq-giving-b-of-t (boundary.h).  Used: -2 int Delta eps ds.
 *   dtrg2         R_G dR_G/dtau = phi_inf drops 1/zeta: Eq. tension-integral-eq
 *                 gives zeta int_0^s d_tau r_par = phi.  Used: phi_inf/zeta, in
 *                 general d(R_G^2)/dtau = (2/(zeta L)) int_0^L phi ds.
 *   zero-tension-relaxation  e^(-q^4 (tau - tau_f)): the amplification
 *                 factor with Phi frozen gives e^(-2 q^4 (tau - tau_f)), which
 *                 is what this solver has (I(0, tau) = int eps0 (e^(-2 q^4 tau) - 1) dq).
 *
 * Thread safety: a bk_adiabatic handle is used by one thread at a time;
 * distinct handles are independent.
 */
#ifndef BUCKLE_ADIABATIC_H
#define BUCKLE_ADIABATIC_H

#include <stddef.h>

#include "buckle/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* zeta_par / zeta_perp of the paper's free-draining convention (Sec.
 * adiabatic_approximation); the default when a spectrum's zeta_hat is 0. */
#define BK_ZETA_HAT 0.5

enum bk_eps0_kind {
    BK_EPS0_POWER,   /* eps0 = Lambda^(1-beta) q^-beta             */
    BK_EPS0_THERMAL, /* power law with beta = 2, Lambda = pi lp (3D) */
    BK_EPS0_TABLE    /* tabulated points, log-log interpolation     */
};

enum bk_eps0_modes {
    BK_EPS0_CONTINUUM = 0, /* integral over q (the paper's adiabatic eq.) */
    BK_EPS0_DISCRETE,      /* sum over the hinged modes q_n = n pi / L     */
    BK_EPS0_FREE           /* sum over the free rod's eigenmodes k_n       */
};

/* The most modes a discrete spectrum's sums take (above it the continuum
 * applies). */
#define BK_ADIABATIC_MODES_MAX 200000

/* An initial spectrum eps0(q) (reduced units: q in 1/length, eps0 dq the
 * stored length per unit length).  A value type; the table arrays are
 * borrowed (not copied) and must outlive the calls that use them. */
typedef struct bk_eps0 {
    enum bk_eps0_kind kind;
    double beta;           /* power law exponent (thermal: 2)               */
    double Lambda;         /* power law length (thermal: pi lp, 2D 2 pi lp) */
    double qmin;           /* lower cutoff; 0 = none                        */
    double qmax;           /* upper cutoff; 0 = none                        */
    const double *q, *eps; /* table: n points                               */
    size_t n;
    enum bk_eps0_modes modes;
    int dims;        /* thermal: 3 (default, also 0) or 2             */
    double zeta_hat; /* zeta_par/zeta_perp; 0: BK_ZETA_HAT (see above) */
} bk_eps0;

/* Constructors (no cutoffs, continuum modes, zeta_hat 1/2).  bk_eps0_thermal
 * is the 3D one (two transverse components); _thermal_dims takes dims = 2
 * or 3 (units.h, bk_thermal_Lambda). */
BK_API bk_eps0 bk_eps0_power(double beta, double Lambda);
BK_API bk_eps0 bk_eps0_thermal(double lp);
BK_API bk_eps0 bk_eps0_thermal_dims(double lp, int dims);

/* zeta of a spectrum: its zeta_hat, or BK_ZETA_HAT when that is 0. */
BK_API double bk_eps0_zeta(const bk_eps0 *sp);

/* The n-th bending eigenmode (n >= 1) of a free rod of length L:
 * k_n L, the n-th positive root of cos x cosh x = 1 (x = 0 and the rigid
 * modes excluded), to within 2 ulp: Newton's method (GSL
 * gsl_root_fdfsolver_newton) on cos x - 1/cosh x from (n + 1/2) pi for
 * n <= 12; (n + 1/2) pi beyond (the difference, ~2 e^(-(n + 1/2) pi), is
 * below half an ulp there).  0 for n < 1. */
BK_API double bk_free_mode_x(double n);
BK_API bk_eps0 bk_eps0_table(const double *q, const double *eps, size_t n);

/* eps0(q) of the spectrum (0 outside its cutoffs), for checks and plots. */
BK_API double bk_eps0_eval(const bk_eps0 *sp, double q);

/* Stored length int eps0 dq within the spectrum (sum for discrete modes, L
 * needed then), or 0 when it diverges (no lower cutoff with beta >= 1 or no
 * upper one with beta <= 1 ... reported in *finite).  Statuses: BK_EINVAL. */
BK_API enum bk_status bk_eps0_stored_length(const bk_eps0 *sp, double L, double *eps_total,
                                            int *finite, bk_error *err) BK_WUR;

/* Check a spectrum (and L > 0 finite when its modes are discrete).
 * Statuses: BK_EINVAL (malformed), BK_EDOM (no adiabatic solution exists:
 * beta <= 1 without qmax, beta >= 3 without qmin, beta >= 5). */
BK_API enum bk_status bk_eps0_check(const bk_eps0 *sp, double L, bk_error *err) BK_WUR;

/* ---- bulk (L -> infinity, or mid-rod when the ends are independent) ------ */

/* Bulk values at time tau: Phi_b (root of I(Phi, tau) = 0), phi_b = dPhi_b/dtau
 * (= sqrt(alpha_beta/tau) for a power law without cutoffs, 1 < beta < 3),
 * and alpha_b = Phi_b^2/(4 tau).  L is used for discrete modes only (pass
 * any positive number otherwise).  Statuses: BK_EINVAL, BK_EDOM (also when
 * alpha_b would exceed 150: the lowest mode has relaxed, or a type I bulk so
 * peaked that chi = min(xi, 1) holds), BK_ETOL, BK_ERANGE, BK_EMAXITER (the
 * bulk root did not converge), BK_ENOMEM. */
BK_API enum bk_status bk_adiabatic_bulk(const bk_eps0 *sp, double L, double tau, double tol,
                                        bk_value *Phi_b, bk_value *phi_b, double *alpha_b,
                                        bk_error *err) BK_WUR;

/* Which formula the boundary-layer width lambda uses. */
enum bk_lambda_def {
    BK_LAMBDA_BETA,   /* Eq. lambda-beta: zeta^-1/2 Lambda^((beta-1)/2) tau^((3-beta)/8),
                         power law (thermal) with 1 < beta < 3                 */
    BK_LAMBDA_B_OF_T, /* Eq. b-of-t: 2 (zeta eps0)^-1/2 (tau alpha_b)^1/4, with
                         eps0 = int eps0 dq, power law with beta <= 1 (type I) */
    BK_LAMBDA_GENERAL /* lambda^2 = 2 Phi_b / (zeta |I(0, tau)|): the length over
                         which the release at a tension-free end alone builds up
                         Phi_b (Phi'' = zeta I(0) from Phi = 0); tables, beta >= 3.
                         It equals Eq. b-of-t once the modes up to the cutoff have
                         relaxed, and (2 psi_inf/|c_0|)^1/2 lambda_beta for type II. */
};
BK_API const char *bk_lambda_def_name(enum bk_lambda_def def); /* "lambda-beta", ... */

/* lambda(tau) (relative error in ->err), and which definition was used.
 * Statuses as bk_adiabatic_bulk. */
BK_API enum bk_status bk_adiabatic_lambda(const bk_eps0 *sp, double L, double tau, double tol,
                                          bk_value *lambda, enum bk_lambda_def *def,
                                          bk_error *err) BK_WUR;

/* Crossover time tau_f: lambda(tau_f) = L (Eq. tension-rel-time).  Closed
 * form for lambda-beta; otherwise a root in ln tau (GSL Brent) of the bulk
 * solution.  Statuses as bk_adiabatic_bulk; BK_ENOSOL if lambda(tau) = L
 * has no root in 1e-300 <= tau <= 1e300. */
BK_API enum bk_status bk_adiabatic_tau_f(const bk_eps0 *sp, double L, double tol, bk_value *tau_f,
                                         bk_error *err) BK_WUR;

/* ---- the whole rod --------------------------------------------------------- */

typedef struct bk_adiabatic bk_adiabatic;

/* A workspace (about 200 kB).  NULL on allocation failure.  Owns no other
 * workspace; free with bk_adiabatic_free (NULL-safe). */
BK_API bk_adiabatic *bk_adiabatic_alloc(void) BK_WUR;
BK_API void bk_adiabatic_free(bk_adiabatic *a);

/* The scaled data of one end at time tau, in the variables of the method
 * above (psi = Phi/sqrt(tau), x = s/ell, v = sqrt(tau) phi, psi_xx = F(psi)):
 * the bulk root psi_b of F, and the end's tail psi_b - psi ~ Y e^(-k x),
 * k^2 = F'(psi_b) (Eq. classical-mech-ode-for-Phi linearised about Phi_b),
 * and the deficit it holds.  The scene classifier
 * (scene.h) sizes the effects of the ends from these. */
typedef struct bk_adiabatic_end {
    double psi_b;    /* Phi_b / sqrt(tau)                               */
    double v_b;      /* sqrt(tau) phi_b                                 */
    double dF_b;     /* F'(psi_b) > 0                                   */
    double k;        /* sqrt(dF_b): the tail's decay rate in x          */
    double ell;      /* the similarity length: s = ell x                */
    bk_value lambda; /* the boundary-layer width, as bk_adiabatic_lambda */
    enum bk_lambda_def lambda_def;
    /* with_end only (else lnY = -inf, D = {0, 0}): */
    double lnY; /* ln Y of the tail                                */
    bk_value D; /* int_0^inf (psi_b - psi) dx                      */
} bk_adiabatic_end;

/* Fill *out at time tau for the spectrum sp (L for discrete modes only, as
 * bk_adiabatic_bulk).  With with_end = 0 the bulk and lambda only (no
 * quadrature); otherwise the end's profile too.  Uses a as scratch: a
 * solve it held is forgotten.  Statuses: BK_EINVAL, BK_EDOM, BK_ETOL,
 * BK_ERANGE, BK_EMAXITER, BK_ENOMEM. */
BK_API enum bk_status bk_adiabatic_end_solve(bk_adiabatic *a, const bk_eps0 *sp, double L,
                                             double tau, double tol, int with_end,
                                             bk_adiabatic_end *out, bk_error *err) BK_WUR;

/* Solve at time tau > 0 on a rod of length L > 0 (finite).  The spectrum is
 * copied (tables: the interpolant is built here, the arrays are not kept).
 * Statuses: BK_EINVAL, BK_EDOM, BK_ETOL, BK_ERANGE, BK_EMAXITER, BK_ENOMEM. */
BK_API enum bk_status bk_adiabatic_solve(bk_adiabatic *a, const bk_eps0 *sp, double L, double tau,
                                         double tol, bk_error *err) BK_WUR;

/* The profile at n arc lengths s[i] in [0, L] (any order): Phi(s) and
 * phi(s) = dPhi/dtau, each with an absolute error estimate.  Any output
 * pointer may be NULL (phi costs two more quadratures, done once per solve).
 * Statuses: BK_EINVAL (s outside [0, L], no solve yet), BK_ETOL. */
BK_API enum bk_status bk_adiabatic_profile(bk_adiabatic *a, const double *s, size_t n,
                                           double *Phi, double *phi, double *Phi_err,
                                           double *phi_err, bk_error *err) BK_WUR;

/* Scalars of a solved rod.  All values finite; errors absolute. */
typedef struct bk_adiabatic_result {
    double tau, L, tol;
    bk_value Phi_bulk, phi_bulk; /* L -> infinity                              */
    bk_value Phi_mid, phi_mid;   /* at s = L/2                                  */
    double alpha_bulk;           /* Phi_b^2 / (4 tau)                           */
    double Q_bulk;               /* characteristic wave number sqrt(Phi_b/(2 tau)) */
    bk_value lambda;             /* boundary-layer width (see lambda_def)       */
    enum bk_lambda_def lambda_def;
    double lambda_over_L;
    double ell;           /* the similarity length sqrt(sqrt(tau)/(zeta eps_s)) */
    double mid_deficit;   /* (Phi_b - Phi_m)/Phi_b: how much the ends reach the middle */
    int ends_independent; /* mid_deficit below 1e-280: a semi-infinite end */
    bk_value Phi_prime_0; /* dPhi/ds at s = 0                             */
    /* delta R_par(tau) = 2 Phi'(0)/zeta = -int_0^L I(Phi(s), tau) ds: the stored
     * length released (Eqs. del-r-exact, del-r-exact2, rparsum, with the signs
     * corrected as above; exact here, since the release integrates to the end
     * slopes by Eq. classical-mech-ode-for-Phi) */
    bk_value delta_R;
    size_t evals; /* integrand evaluations so far               */
    int panels;   /* Chebyshev panels of s(Phi)                  */
    int K;        /* moments C_k used                            */
} bk_adiabatic_result;

/* Statuses: BK_EINVAL (no solve yet). */
BK_API enum bk_status bk_adiabatic_get(const bk_adiabatic *a, bk_adiabatic_result *out,
                                       bk_error *err) BK_WUR;

/* delta R_G_par(tau) (Eq. dtrg2, taken to leading order in r_par, with
 * R_G(0) = L/(2 sqrt 3)): d(R_G^2)/dtau = (2/(zeta L)) int_0^L phi ds, hence
 *     delta R_G = sqrt(3)/(zeta L^2) * 2 int_0^L Phi(s, tau) ds,
 * which is 2 sqrt(3) Phi_b/(zeta L) ~ tau^(1/2) while lambda << L (the
 * paper's R_G dR_G/dtau = phi_inf, with the factor 1/zeta it drops).  One more
 * quadrature, done once per solve.  Statuses: BK_EINVAL, BK_ETOL, BK_ERANGE,
 * BK_ENOMEM. */
BK_API enum bk_status bk_adiabatic_delta_RG(bk_adiabatic *a, bk_value *delta_RG,
                                            bk_error *err) BK_WUR;

/* ---- further observables of a solved rod (paper Secs. adiabatic_approximation
 * and simulation) ------------------------------------------------------------ */

/* The local stored-length release Delta eps_l(s, tau) = I(Phi(s), tau) =
 * Phi''(s)/zeta (Eqs. coarse-graining, locally-stored-length): the change of
 * stored length per unit length, < 0 where length has been released (at the
 * ends), 0 in a bulk that is still confined.  At n arc lengths s[i] in [0, L],
 * with absolute errors (deps_err may be NULL).  Statuses: BK_EINVAL (s outside
 * [0, L], no solve yet), BK_ETOL, BK_ERANGE. */
BK_API enum bk_status bk_adiabatic_release(bk_adiabatic *a, const double *s, size_t n,
                                           double *deps, double *deps_err, bk_error *err) BK_WUR;

/* The local mode spectrum eps(q, tau; s) = eps0(q) exp[2 q^2 (Phi(s) - q^2 tau)]
 * (Eq. amplific-fac with the local Phi, Fig. terminal-relaxation) at arc length
 * s in [0, L] (L/2: mid-rod) for n wave numbers q[i] > 0, with absolute errors
 * (eps_err may be NULL).  For discrete modes it is the continuum density at
 * those q.  Statuses: BK_EINVAL, BK_ERANGE. */
BK_API enum bk_status bk_adiabatic_spectrum(bk_adiabatic *a, double s, const double *q, size_t n,
                                            double *eps, double *eps_err, bk_error *err) BK_WUR;

/* The wave numbers at which /tension and scenes show the mode spectrum: n >= 2
 * points, logarithmic, from the lowest free-rod mode k_1 = 4.730/L (or the
 * spectrum's start) to 4 tau^(-1/4) (or the spectrum's end; ten times the
 * start when that end lies below it).  sp must pass bk_eps0_check. */
BK_API void bk_adiabatic_spectrum_grid(const bk_eps0 *sp, double L, double tau, double *q,
                                       size_t n);

/* Rod integrals of a solved rod (reduced units: kappa = zeta_perp = 1):
 *   w2           w^2 = L^-1 int r_perp^2 ds = (2/L) int ds sum_n eps_n(s) k_n^-2
 *                over the free rod's bending modes k_n (Eq. golubo1, bk_free_mode_x),
 *                eps_n = (pi/L) eps0(k_n) A(k_n, Phi(s)): a length^2;
 *   energy       the bending energy E/kappa = int ds int q^2 eps(q, tau; s) dq
 *                = (1/2) int dI/dPhi ds (a 1/length; E in J is kappa times it);
 *   dissipation  the dissipation rate -dE/dtau = -int ds [phi d2I/dPhi2/2 -
 *                d3I/dPhi3/4] (a 1/length^5; in W it is kappa^2/zeta_perp times
 *                it): the free ends do no work, so it is what the friction
 *                dissipates, > 0.
 * Errors absolute.  Statuses: BK_EINVAL (no solve), BK_ETOL (w2 needs more
 * than BK_ADIABATIC_MODES_MAX modes), BK_ERANGE, BK_ENOMEM, BK_ECANCELED
 * (bk_interrupted() during the sum over modes). */
typedef struct bk_adiabatic_energetics {
    bk_value w2, energy, dissipation;
} bk_adiabatic_energetics;
BK_API enum bk_status bk_adiabatic_energetics_get(bk_adiabatic *a, bk_adiabatic_energetics *out,
                                                  bk_error *err) BK_WUR;

#ifdef __cplusplus
}
#endif
#endif
