/* SPDX-License-Identifier: GPL-3.0-or-later */
/* bkt_sim_rods.h — the simulator's rods as tests/core/test_sim*.c and
 * bench/bench_simulate.c set them up, in one place:
 *  - the confined rod between walls with the confined solver's flat modes
 *    (test_sim's exactness, the peer comparison);
 *  - the free rod with a beta = 2 power-law spectrum eps0(q) = q^-2/2000
 *    and a lower cutoff (the checks of the paper's predictions). */
#ifndef BKT_SIM_RODS_H
#define BKT_SIM_RODS_H

#include "buckle/adiabatic.h"
#include "buckle/sim.h"

/* hinged ends, N deterministic flat modes of stored length eps0, M intervals */
static inline bk_sim_params bkt_sim_hinged(double N, size_t M, double eps0, double tol)
{
    bk_sim_params p = bk_sim_params_default();
    p.ends = BK_SIM_HINGED;
    p.M = M;
    p.modes.kind = BK_SPECTRUM_FLAT;
    p.modes.N = N;
    p.eps0 = eps0;
    p.tol = tol;
    return p;
}

/* free ends, Gaussian modes of eps0(q) = q^-2/2000 above qmin, ds = L/M,
 * tol 1e-4 (the ensembles' tolerance) */
static inline bk_sim_params bkt_sim_free_beta2(double L, size_t M, double qmin,
                                               unsigned long seed)
{
    bk_sim_params p = bk_sim_params_default();
    p.L = L;
    p.M = M;
    p.init = BK_SIM_INIT_EPS0;
    p.spectrum = bk_eps0_power(2.0, 2000.0);
    p.spectrum.qmin = qmin;
    p.tol = 1e-4;
    p.seed = seed;
    return p;
}

#endif
