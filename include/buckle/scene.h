/* buckle/scene.h — a relaxing rod in physical units, computed only as far as
 * the requested observables need (issue 6; paper Secs. free-relaxation and
 * simulation).
 *
 * A scene is a rod (length, stiffness), a solvent (viscosity, temperature),
 * an initial spectrum eps0(q) (SI: q in 1/m, Lambda and lp in m, a table's
 * eps0 in m), a list of times (s) and a set of observables.  For every time
 * the scene classifies the state of the rod and decides, effect by effect,
 * whether it changes the requested observables by more than the tolerance:
 *
 *   free ends        the boundary layers of width lambda (Eq. lambda-beta,
 *                    b-of-t); mid-rod observables skip them while the ends'
 *                    influence at L/2, ~ 2 Y e^(-k L/(2 ell)), is below tol;
 *   end interaction  the two layers overlapping (finite L): skipped while
 *                    that influence is below tol, else the general solver;
 *   discreteness     the modes q_n = n pi/L of the finite rod instead of the
 *                    continuum: size ~ |zeta(beta-2)| (pi tau^(1/4)/L)^(3-beta)
 *                    (Euler-Maclaurin / zeta-regularised sum), computed by the
 *                    mode sum when needed (power and thermal spectra);
 *   upper cutoff     qmax: relative size ~ (qmax tau^(1/4))^(1-beta)/(beta-1)
 *                    for type II, always included for type I;
 *   lower cutoff     a given qmin: size ~ (qmin tau^(1/4))^(3-beta)/(3-beta).
 *
 * and picks the cheapest method valid there: the bulk similarity amplitude
 * (bk_similarity_alpha), the type II boundary-layer similarity solution
 * (bk_boundary_type2), the bulk root of the continuum constraint
 * (bk_adiabatic_bulk), or the general adiabatic solver (adiabatic.h).  Every
 * decision is reported with the number that made it.  Estimates carry a
 * safety factor 10: an effect is skipped when 10 x its estimated relative
 * size is below tol.  The weakly-bending and length-scale-separation
 * assumptions of the theory (eps0 << 1, Q lambda >> 1, Eq. selfconsistency2)
 * are checked and reported, not enforced.
 *
 * Units: bk_units (units.h); tensions in N, lengths in m, times in s.
 */
#ifndef BUCKLE_SCENE_H
#define BUCKLE_SCENE_H

#include <stddef.h>

#include "buckle/adiabatic.h"
#include "buckle/status.h"
#include "buckle/units.h"

#ifdef __cplusplus
extern "C" {
#endif

enum bk_observable {
    BK_OBS_TENSION_MID = 1,     /* f(L/2), N                                  */
    BK_OBS_TENSION_PROFILE = 2, /* f(s) on n_profile points of [0, L], N      */
    BK_OBS_LAMBDA = 4,          /* boundary-layer width, m                     */
    BK_OBS_DELTA_R = 8,         /* delta R_par, m (Eqs. del-r-exact, rparsum)  */
    BK_OBS_DELTA_RG = 16        /* delta R_G_par, m (Eq. dtrg2)                */
};
/* "tension_mid", ... ; and the reverse (0 if unknown). */
const char *bk_observable_name(enum bk_observable o);
unsigned bk_observable_from_name(const char *name);

typedef struct bk_scene {
    bk_rod rod;
    bk_solvent solvent;
    bk_eps0 initial;   /* SI; thermal with Lambda = 0: the rod's lp   */
    const double *t;       /* times, s (> 0, borrowed)                     */
    size_t nt;
    unsigned observables;  /* BK_OBS_* bits                                */
    size_t n_profile;      /* points of a profile (>= 2)                   */
    double tol;            /* relative                                     */
} bk_scene;

#define BK_SCENE_MAX_EFFECTS 8

typedef struct bk_scene_effect {
    const char *name;      /* "free ends", "end interaction", ...         */
    int included;
    double size;           /* estimated relative size (raw: skipped when 10 x size < tol) */
    char criterion[200];   /* the number that decided it                   */
} bk_scene_effect;

typedef struct bk_scene_check {
    const char *name;      /* "weakly bending", "length-scale separation" */
    int holds;
    char criterion[160];
} bk_scene_check;

enum bk_scene_regime {
    BK_SCENE_BULK,         /* bulk power law only: lambda << L and the ends do not matter */
    BK_SCENE_LAYERS,       /* independent boundary layers at the two ends                */
    BK_SCENE_OVERLAP,      /* overlapping layers, tau < tau_f                              */
    BK_SCENE_TERMINAL      /* terminal relaxation, tau > tau_f                             */
};
const char *bk_scene_regime_name(enum bk_scene_regime r);

typedef struct bk_scene_time {
    double t, tau;                 /* s, m^4                                  */
    enum bk_scene_regime regime;
    const char *type;              /* "I", "II", "ground" (tables: by the local slope) */
    double beta_eff;               /* local exponent of eps0 at q ~ tau^(-1/4)  */
    const char *modes;             /* "continuum" or "discrete"                */
    const char *method;            /* the cheapest valid method used           */
    double lambda_over_L, tau_over_tau_f, live_modes, alpha_bulk;
    bk_value lambda;               /* m                                        */
    bk_value tension_mid;          /* N                                        */
    bk_value tension_bulk;         /* N (L -> infinity)                        */
    bk_value delta_R, delta_RG;    /* m                                        */
    double *s, *f, *f_err;         /* profile (n_profile), m and N; owned      */
    unsigned computed;             /* BK_OBS_* bits actually filled            */
    int neff;
    bk_scene_effect effects[BK_SCENE_MAX_EFFECTS];
    int nchecks;
    bk_scene_check checks[4];
    enum bk_status status;         /* BK_OK, or why this time has no values    */
    char message[BK_ERROR_MSG_LEN];
} bk_scene_time;

typedef struct bk_scene_result {
    bk_units units;
    double tol;
    bk_value tau_f;                /* m^4 (0 with tau_f_found = 0)             */
    bk_value t_f;                  /* s                                        */
    int tau_f_found;
    const char *lambda_def;        /* "lambda-beta", "b-of-t", "general"      */
    double eps_total;              /* stored length of the spectrum within the rod's modes */
    size_t nt;
    bk_scene_time *times;          /* nt entries, owned                         */
} bk_scene_result;

/* Run a scene.  *out is allocated (free with bk_scene_result_free, NULL-safe).
 * A time that cannot be solved keeps its status and message in its entry
 * (computed = 0); the run fails only if no time can be solved (then with
 * the first time's status and message).  Statuses: BK_EINVAL (malformed
 * scene: the parameter is named), BK_EDOM, BK_ENOSOL, BK_ETOL, BK_ERANGE,
 * BK_ENOMEM. */
enum bk_status bk_scene_run(const bk_scene *sc, bk_scene_result **out, bk_error *err) BK_WUR;
void bk_scene_result_free(bk_scene_result *r);

#ifdef __cplusplus
}
#endif
#endif
