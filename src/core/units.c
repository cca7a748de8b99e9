/* units.c — SI <-> reduced units (units.h). */
#include "buckle/units.h"

#include <math.h>
#include <string.h>

#include "buckle/adiabatic.h"

#define PI 3.14159265358979323846

static int positive(double x)
{
    return isfinite(x) && x > 0.0;
}

enum bk_status bk_units_init(bk_units *u, const bk_rod *rod, const bk_solvent *solvent,
                             bk_error *err)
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
                            "zeta_perp must be a number >= 0 (Pa s; 0: 4 pi eta)");
    if (!isfinite(rod->kappa) || rod->kappa < 0.0)
        return bk_error_set(err, BK_EINVAL, "kappa", "kappa must be a number >= 0 (J m)");
    if (rod->kappa == 0.0 && !positive(rod->lp))
        return bk_error_set(err, BK_EINVAL, "lp",
                            "give the bending stiffness kappa (J m) or the persistence length "
                            "lp > 0 (m)");
    memset(u, 0, sizeof *u);
    u->L = rod->L;
    u->T = solvent->T;
    u->eta = solvent->eta;
    u->kappa = rod->kappa > 0.0 ? rod->kappa : bk_units_kappa_of_lp(rod->lp, solvent->T);
    u->lp = bk_units_lp_of_kappa(u->kappa, solvent->T);
    u->zeta_perp = solvent->zeta_perp > 0.0 ? solvent->zeta_perp : 4.0 * PI * solvent->eta;
    u->zeta_hat = BK_ZETA_HAT;
    u->zeta_par = u->zeta_hat * u->zeta_perp;
    u->tau_per_s = u->kappa / u->zeta_perp;
    if (!positive(u->kappa) || !positive(u->tau_per_s))
        return bk_error_set(err, BK_EINVAL, "kappa", "kappa / zeta_perp is not representable");
    return BK_OK;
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
