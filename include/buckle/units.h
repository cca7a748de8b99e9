/* buckle/units.h — physical units of libbuckle, in one place.
 *
 * The solvers work in the paper's reduced units (DESIGN 1): lengths as they
 * are, time tau = kappa t / zeta_perp (a length^4), tension phi = f / kappa
 * (a length^-2), zeta_hat = zeta_par / zeta_perp = 1/2.  This module maps SI
 * quantities onto them:
 *
 *     kappa     = lp kB T                 bending stiffness, J m
 *     zeta_perp = 4 pi eta (unless given) transverse friction per length, Pa s
 *     zeta_par  = zeta_hat zeta_perp       (zeta_hat = BK_ZETA_HAT = 1/2)
 *     tau       = kappa t / zeta_perp      m^4, t in s
 *     f         = kappa phi                N, phi in m^-2
 *
 * kB is the exact SI value (2019 redefinition; CODATA 2018).  zeta_perp =
 * 4 pi eta is the slender-body friction with the logarithm ln(L/d) set to 1,
 * the convention of the issue; pass zeta_perp to use another.  Lengths are in
 * metres, so tau is in m^4 (1 um^4 = 1e-24 m^4).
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
    double lp;    /* persistence length, m (used when kappa = 0)        */
} bk_rod;

/* A solvent. */
typedef struct bk_solvent {
    double eta;       /* dynamic viscosity, Pa s                        */
    double T;         /* temperature, K                                 */
    double zeta_perp; /* transverse friction per length, Pa s; 0: 4 pi eta */
} bk_solvent;

/* The conversion factors of one rod in one solvent. */
typedef struct bk_units {
    double L;         /* m                                              */
    double kappa;     /* J m                                            */
    double lp;        /* kappa/(kB T), m                                */
    double T;         /* K                                              */
    double eta;       /* Pa s                                           */
    double zeta_perp; /* Pa s                                           */
    double zeta_par;  /* zeta_hat zeta_perp, Pa s                       */
    double zeta_hat;  /* 1/2                                            */
    double tau_per_s; /* kappa / zeta_perp, m^4/s                       */
} bk_units;

/* Fill *u.  Needs L > 0, eta > 0, T > 0 and kappa > 0 or lp > 0 (all
 * finite; zeta_perp >= 0).  Statuses: BK_EINVAL naming the parameter. */
enum bk_status bk_units_init(bk_units *u, const bk_rod *rod, const bk_solvent *solvent,
                             bk_error *err);

double bk_units_tau(const bk_units *u, double t_seconds);   /* kappa t / zeta_perp, m^4 */
double bk_units_seconds(const bk_units *u, double tau);     /* tau zeta_perp / kappa, s */
double bk_units_newtons(const bk_units *u, double phi);     /* kappa phi, N            */
double bk_units_phi(const bk_units *u, double f_newtons);   /* f / kappa, m^-2         */

/* kappa = lp kB T and its inverse. */
double bk_units_kappa_of_lp(double lp, double T);
double bk_units_lp_of_kappa(double kappa, double T);

#ifdef __cplusplus
}
#endif
#endif
