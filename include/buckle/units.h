/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckle/units.h — physical units of libbuckle, in one place.
 *
 * The solvers work in the paper's reduced units (DESIGN 1): lengths as they
 * are, time tau = kappa t / zeta_perp (a length^4), tension phi = f / kappa
 * (a length^-2), zeta_hat = zeta_par / zeta_perp = 1/2.  This module maps SI
 * quantities onto them:
 *
 *     kappa     = lp kB T                 bending stiffness, J m
 *     zeta_perp = 4 pi eta / (ln p + g_perp(p)),  p = L/d   (slender body)
 *     zeta_par  = 2 pi eta / (ln p + g_par(p))             (slender body)
 *     zeta_hat  = zeta_par / zeta_perp      (-> 1/2 only as ln p -> inf)
 *     tau       = kappa t / zeta_perp      m^4, t in s
 *     f         = kappa phi                N, phi in m^-2
 *
 * Friction (docs/THERMAL-AND-FRICTION.md): with the rod's diameter d the
 * friction per length is that of a slender cylinder, the leading slender-body
 * logarithm ln(L/d) (Batchelor 1970, Cox 1970) with the end corrections of
 * Tirado, Martinez and Garcia de la Torre, J. Chem. Phys. 81, 2047 (1984):
 *     g_perp(p) = 0.839 + 0.185/p + 0.233/p^2,
 *     g_par(p)  = -0.207 + 0.980/p - 0.133/p^2   (fitted for 2 <= p <= 30,
 *                 their large-p limits beyond; we require p >= 10).
 * A given zeta_perp (and zeta_hat) wins over the slender-body value; without
 * a diameter or a zeta_perp, zeta_perp = 4 pi eta and zeta_hat = 1/2 (the
 * paper's free-draining convention, which leaves out ln(L/d) + g_perp, about
 * 8 for actin: units.friction says which rule was used, and a scene flags it).
 *
 * Thermal initial state (equipartition, docs/THERMAL-AND-FRICTION.md): a rod
 * equilibrated at temperature T stores eps0_n = (c/2) kB T/(kappa L q_n^2) per
 * hinged mode with c transverse components, i.e. eps0(q) = 1/(Lambda q^2) with
 *     Lambda = pi kappa/(kB T) = pi lp        (3D, c = 2: the default),
 *     Lambda = 2 pi kappa/(kB T)              (2D, c = 1: a rod in a plane),
 * which reproduces the worm-like chain's <L - R> = L^2/(6 lp) in 3D.  (The
 * paper's "2 Lambda/pi is the persistence length" is off by 2: PAPER-ERRATA.)
 *
 * kB is the exact SI value (2019 redefinition; CODATA 2018).  Lengths are in
 * metres, so tau is in m^4 (1 um^4 = 1e-24 m^4).
 *
 * Thread safety: every function here is pure (no state).
 */
#ifndef BUCKLE_UNITS_H
#define BUCKLE_UNITS_H

#include "buckle/status.h"

#ifdef __cplusplus
extern "C" {
#endif

#define BK_BOLTZMANN 1.380649e-23 /* J/K, exact (SI 2019; CODATA 2018) */

/* A rod: length and stiffness (kappa, or persistence length lp at the
 * solvent's temperature when kappa = 0). */
typedef struct bk_rod {
    double L;     /* contour length, m                                  */
    double kappa; /* bending stiffness, J m; 0: lp kB T                 */
    double lp;    /* persistence length kappa/(kB T), m (when kappa = 0) */
    double d;     /* diameter, m; 0: unknown (no slender-body friction)  */
} bk_rod;

/* A solvent. */
typedef struct bk_solvent {
    double eta;       /* dynamic viscosity, Pa s                        */
    double T;         /* temperature, K                                 */
    double zeta_perp; /* transverse friction per length, Pa s; 0: from d */
    double zeta_hat;  /* zeta_par/zeta_perp; 0: from d, else 1/2         */
    double rho;       /* density, kg/m^3; 0: BK_WATER_DENSITY            */
} bk_solvent;

#define BK_WATER_DENSITY 998.2 /* kg/m^3, water at 20 C                  */

/* Which rule gave the friction coefficients. */
enum bk_friction_rule {
    BK_FRICTION_SLENDER_BODY, /* from the diameter d (Tirado et al. 1984) */
    BK_FRICTION_GIVEN,        /* zeta_perp given                          */
    BK_FRICTION_FREE_DRAINING /* no d, no zeta_perp: 4 pi eta, zeta_hat 1/2 */
};
BK_API const char *bk_friction_rule_name(enum bk_friction_rule r); /* "slender body", ... */

/* The conversion factors of one rod in one solvent. */
typedef struct bk_units {
    double L;         /* m                                              */
    double kappa;     /* J m                                            */
    double lp;        /* kappa/(kB T), m                                */
    double T;         /* K                                              */
    double eta;       /* Pa s                                           */
    double zeta_perp; /* Pa s                                           */
    double zeta_par;  /* zeta_hat zeta_perp, Pa s                       */
    double zeta_hat;  /* zeta_par / zeta_perp                           */
    double tau_per_s; /* kappa / zeta_perp, m^4/s                       */
    double d;         /* diameter, m (0: unknown)                       */
    double rho;       /* solvent density, kg/m^3                        */
    enum bk_friction_rule friction;
} bk_units;

/* Fill *u.  Needs L > 0, eta > 0, T > 0 and kappa > 0 or lp > 0 (all
 * finite; zeta_perp >= 0, 0 <= zeta_hat <= 1, d >= 0 with L/d >= 10 when
 * given, rho >= 0).  Statuses: BK_EINVAL naming the parameter. */
BK_API enum bk_status bk_units_init(bk_units *u, const bk_rod *rod, const bk_solvent *solvent,
                                    bk_error *err) BK_WUR;

BK_API double bk_units_tau(const bk_units *u, double t_seconds); /* kappa t / zeta_perp, m^4 */
BK_API double bk_units_seconds(const bk_units *u, double tau);   /* tau zeta_perp / kappa, s */
BK_API double bk_units_newtons(const bk_units *u, double phi);   /* kappa phi, N            */
BK_API double bk_units_phi(const bk_units *u, double f_newtons); /* f / kappa, m^-2         */

/* Slender-body friction per length of a cylinder of length L and diameter
 * d in a solvent of viscosity eta (the formulas above; L/d >= 10).  Any
 * output may be NULL.  Statuses: BK_EINVAL naming L, d or eta. */
BK_API enum bk_status bk_slender_body_friction(double L, double d, double eta, double *zeta_perp,
                                               double *zeta_par, bk_error *err) BK_WUR;

/* Lambda of the thermal spectrum eps0(q) = 1/(Lambda q^2) of a rod of
 * persistence length lp = kappa/(kB T) with dims = 3 (two transverse
 * components; 0 means 3) or 2 (one): pi lp or 2 pi lp.  0 for other dims. */
BK_API double bk_thermal_Lambda(double lp, int dims);
/* The inverse: lp = kappa/(kB T) from Lambda. */
BK_API double bk_thermal_lp(double Lambda, int dims);

/* The viscous (momentum-diffusion) time rho d^2 / eta of the rod's cross
 * section, s (0 without a diameter): the theory is overdamped for t >> it. */
BK_API double bk_units_viscous_time(const bk_units *u);

/* kappa = lp kB T and its inverse. */
BK_API double bk_units_kappa_of_lp(double lp, double T);
BK_API double bk_units_lp_of_kappa(double kappa, double T);

#ifdef __cplusplus
}
#endif
#endif
