/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_umbrella.c — a program that includes only the umbrella header
 * buckle/buckle.h compiles warning-free (the project's warnings, -Werror in
 * CI) and links: one call into every public header. */
#include "buckle/buckle.h"

int main(void)
{
    bk_library_init(); /* status.h        */
    int bad = 0;
    bad |= bk_strerror(BK_OK) == NULL;
    bad |= bk_amplification_log(1.0, 0.0, 0.0) != 0.0; /* amplification.h */
    bad |= bk_regime_name(BK_REGIME_II) == NULL;       /* similarity.h    */
    bk_value ac;                                       /* boundary.h      */
    bad |= bk_boundary_type1_bound(0.5, 1e-8, &ac, NULL) != BK_OK || !(ac.val > 0.0);
    bad |= bk_spectrum_name(BK_SPECTRUM_FLAT) == NULL; /* confined.h      */
    bk_eps0 sp = bk_eps0_thermal(1.0);                 /* adiabatic.h     */
    bad |= sp.kind != BK_EPS0_THERMAL || !(sp.beta == 2.0);
    bad |= !(bk_units_kappa_of_lp(1.0, 300.0) > 0.0);          /* units.h         */
    bad |= bk_observable_from_name("lambda") != BK_OBS_LAMBDA; /* scene.h         */
    bk_sim_params simp = bk_sim_params_default();              /* sim.h           */
    bad |= simp.M < BK_SIM_M_MIN || bk_sim_scalar_name(BK_SIM_WIDTH) == NULL;
    bad |= BK_VERSION[0] == '\0';
    return bad;
}
