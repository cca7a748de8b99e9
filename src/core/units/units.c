/* SPDX-License-Identifier: GPL-3.0-or-later */
/* units.c — SI <-> reduced units, slender-body friction and the thermal
 * amplitude (units.h). */
#include "buckle/units.h"

#include <math.h>
#include <string.h>

#include "constants.h"

/* Slender cylinders only: below this aspect ratio L/d the end corrections
 * of Tirado et al. are extrapolated and the rod is no filament. */
#define SLENDER_MIN_ASPECT 10.0

static int positive(double x)
{
    return isfinite(x) && x > 0.0;
}

const char *bk_friction_rule_name(enum bk_friction_rule r)
{
    switch (r) {
    case BK_FRICTION_SLENDER_BODY: return "slender body";
    case BK_FRICTION_GIVEN: return "given";
    case BK_FRICTION_FREE_DRAINING: return "free draining";
    }
    return "?";
}

enum bk_status bk_slender_body_friction(double L, double d, double eta, double *zeta_perp,
                                        double *zeta_par, bk_error *err)
{
    if (!positive(L))
        return bk_error_set(err, BK_EINVAL, "L", "the rod length L must be a number > 0 (m)");
    if (!positive(d))
        return bk_error_set(err, BK_EINVAL, "d", "the diameter d must be a number > 0 (m)");
    if (!positive(eta))
        return bk_error_set(err, BK_EINVAL, "eta",
                            "the solvent viscosity eta must be a number > 0 (Pa s)");
    double p = L / d;
    if (!(p >= SLENDER_MIN_ASPECT))
        return bk_error_set(err, BK_EINVAL, "d",
                            "L/d = %.3g: slender-body friction needs a slender rod, L/d >= %g", p,
                            SLENDER_MIN_ASPECT);
    double lp = log(p), ip = 1.0 / p;
    double g_perp = 0.839 + (0.185 + 0.233 * ip) * ip;
    double g_par = -0.207 + (0.980 - 0.133 * ip) * ip;
    if (zeta_perp)
        *zeta_perp = 4.0 * BKP_PI * eta / (lp + g_perp);
    if (zeta_par)
        *zeta_par = 2.0 * BKP_PI * eta / (lp + g_par);
    return BK_OK;
}

double bk_thermal_Lambda(double lp, int dims)
{
    if (dims == 0 || dims == 3)
        return BKP_PI * lp;
    if (dims == 2)
        return 2.0 * BKP_PI * lp;
    return 0.0;
}

double bk_thermal_lp(double Lambda, int dims)
{
    if (dims == 0 || dims == 3)
        return Lambda / BKP_PI;
    if (dims == 2)
        return Lambda / (2.0 * BKP_PI);
    return 0.0;
}

static enum bk_status check_inputs(const bk_rod *rod, const bk_solvent *solvent, bk_error *err)
{
    if (rod == NULL || solvent == NULL)
        return bk_error_set(err, BK_EINVAL, "rod", "a rod and a solvent are needed");
    if (!positive(rod->L))
        return bk_error_set(err, BK_EINVAL, "L", "the rod length L must be a number > 0 (m)");
    if (!positive(solvent->eta))
        return bk_error_set(err, BK_EINVAL, "eta",
                            "the solvent viscosity eta must be a number > 0 (Pa s)");
    if (!positive(solvent->T))
        return bk_error_set(err, BK_EINVAL, "T", "the temperature T must be a number > 0 (K)");
    if (!isfinite(solvent->zeta_perp) || solvent->zeta_perp < 0.0)
        return bk_error_set(err, BK_EINVAL, "zeta_perp",
                            "zeta_perp must be a number >= 0 (Pa s; 0: from the diameter)");
    if (!isfinite(solvent->zeta_hat) || solvent->zeta_hat < 0.0 || solvent->zeta_hat > 1.0)
        return bk_error_set(err, BK_EINVAL, "zeta_hat",
                            "zeta_hat = zeta_par/zeta_perp must be a number in (0, 1] (0: from "
                            "the diameter, else 1/2)");
    if (!isfinite(solvent->rho) || solvent->rho < 0.0)
        return bk_error_set(err, BK_EINVAL, "rho",
                            "the solvent density rho must be a number >= 0 (kg/m^3; 0: water)");
    if (!isfinite(rod->d) || rod->d < 0.0)
        return bk_error_set(err, BK_EINVAL, "d", "the diameter d must be a number >= 0 (m)");
    if (!isfinite(rod->kappa) || rod->kappa < 0.0)
        return bk_error_set(err, BK_EINVAL, "kappa", "kappa must be a number >= 0 (J m)");
    if (rod->kappa == 0.0 && !positive(rod->lp))
        return bk_error_set(err, BK_EINVAL, "lp",
                            "give the bending stiffness kappa (J m) or the persistence length "
                            "lp > 0 (m)");
    return BK_OK;
}

/* zeta_perp, zeta_par, zeta_hat and the rule that gave them */
static enum bk_status friction(bk_units *u, const bk_rod *rod, const bk_solvent *solvent,
                               bk_error *err)
{
    double zp = 0.0, zl = 0.0;
    if (rod->d > 0.0) {
        enum bk_status st = bk_slender_body_friction(rod->L, rod->d, solvent->eta, &zp, &zl, err);
        if (st != BK_OK)
            return st;
    }
    if (solvent->zeta_perp > 0.0) {
        u->friction = BK_FRICTION_GIVEN;
        u->zeta_perp = solvent->zeta_perp;
        u->zeta_hat = rod->d > 0.0 ? zl / zp : 0.5;
    } else if (rod->d > 0.0) {
        u->friction = BK_FRICTION_SLENDER_BODY;
        u->zeta_perp = zp;
        u->zeta_hat = zl / zp;
    } else {
        u->friction = BK_FRICTION_FREE_DRAINING;
        u->zeta_perp = 4.0 * BKP_PI * solvent->eta;
        u->zeta_hat = 0.5;
    }
    if (solvent->zeta_hat > 0.0)
        u->zeta_hat = solvent->zeta_hat;
    u->zeta_par = u->zeta_hat * u->zeta_perp;
    return BK_OK;
}

enum bk_status bk_units_init(bk_units *u, const bk_rod *rod, const bk_solvent *solvent,
                             bk_error *err)
{
    enum bk_status st = check_inputs(rod, solvent, err);
    if (st != BK_OK)
        return st;
    memset(u, 0, sizeof *u);
    u->L = rod->L;
    u->d = rod->d;
    u->T = solvent->T;
    u->eta = solvent->eta;
    u->rho = solvent->rho > 0.0 ? solvent->rho : BK_WATER_DENSITY;
    u->kappa = rod->kappa > 0.0 ? rod->kappa : bk_units_kappa_of_lp(rod->lp, solvent->T);
    u->lp = bk_units_lp_of_kappa(u->kappa, solvent->T);
    if ((st = friction(u, rod, solvent, err)) != BK_OK)
        return st;
    u->tau_per_s = u->kappa / u->zeta_perp;
    if (!positive(u->kappa) || !positive(u->tau_per_s))
        return bk_error_set(err, BK_EINVAL, "kappa", "kappa / zeta_perp is not representable");
    return BK_OK;
}

double bk_units_viscous_time(const bk_units *u)
{
    return u->rho * u->d * u->d / u->eta;
}

double bk_units_tau(const bk_units *u, double t)
{
    return u->tau_per_s * t;
}

double bk_units_seconds(const bk_units *u, double tau)
{
    return tau / u->tau_per_s;
}

double bk_units_newtons(const bk_units *u, double phi)
{
    return u->kappa * phi;
}

double bk_units_phi(const bk_units *u, double f)
{
    return f / u->kappa;
}

double bk_units_kappa_of_lp(double lp, double T)
{
    return lp * BK_BOLTZMANN * T;
}

double bk_units_lp_of_kappa(double kappa, double T)
{
    return kappa / (BK_BOLTZMANN * T);
}
