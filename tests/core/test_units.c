/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_units.c — SI <-> reduced units (buckle/units.h): kB, kappa = lp kB T,
 * zeta_perp = 4 pi eta, tau = kappa t/zeta_perp, f = kappa phi; round trips
 * and every invalid input. */
#include <float.h>
#include <math.h>

#include "bk_test.h"
#include "buckle/adiabatic.h"
#include "buckle/units.h"

static int close_rel(double a, double b, double k)
{
    return fabs(a - b) <= k * DBL_EPSILON * fmax(fabs(a), fabs(b));
}

static void test_values(void)
{
    bkt_ok(BK_BOLTZMANN == 1.380649e-23, "kB is the exact SI value 1.380649e-23 J/K");
    /* actin: lp = 17 um at 20 C in water */
    bk_rod rod = {.L = 10e-6, .lp = 17e-6};
    bk_solvent sol = {.eta = 1.0e-3, .T = 293.15};
    bk_units u;
    bk_error err;
    enum bk_status st = bk_units_init(&u, &rod, &sol, &err);
    bkt_ok(st == BK_OK, "actin units: status %d %s", st, err.msg);
    /* references (exact arithmetic of the definitions):
     * kappa = 17e-6 * 1.380649e-23 * 293.15 = 6.88053332395e-26 J m
     * zeta_perp = 4 pi 1e-3 = 0.012566370614359172 Pa s */
    double kappa = 17e-6 * 1.380649e-23 * 293.15;
    bkt_ok(close_rel(u.kappa, kappa, 2), "kappa = lp kB T = %.17g (ref %.17g)", u.kappa, kappa);
    bkt_ok(close_rel(u.kappa, 6.88053332395e-26, 4), "kappa = 6.88053332395e-26 J m");
    bkt_ok(close_rel(u.zeta_perp, 0.012566370614359172, 2), "zeta_perp = 4 pi eta = %.17g",
           u.zeta_perp);
    bkt_ok(u.zeta_hat == 0.5 && close_rel(u.zeta_par, 0.5 * u.zeta_perp, 1),
           "zeta_par = zeta_perp / 2");
    bkt_ok(close_rel(u.tau_per_s, kappa / (4.0 * 3.14159265358979323846 * 1e-3), 4),
           "tau per second = kappa / zeta_perp = %.6g m^4/s", u.tau_per_s);
    bkt_ok(close_rel(u.lp, 17e-6, 4), "lp back from kappa: %.17g", u.lp);
    /* round trips */
    double worst = 0.0;
    for (double t = 1e-12; t < 1e6; t *= 7.3) {
        double tau = bk_units_tau(&u, t), t2 = bk_units_seconds(&u, tau);
        worst = fmax(worst, fabs(t2 - t) / t);
    }
    bkt_ok(worst <= 2 * DBL_EPSILON, "t -> tau -> t round trip (worst %.2g)", worst);
    worst = 0.0;
    for (double phi = 1e-6; phi < 1e20; phi *= 9.1) {
        double f = bk_units_newtons(&u, phi), p2 = bk_units_phi(&u, f);
        worst = fmax(worst, fabs(p2 - phi) / phi);
    }
    bkt_ok(worst <= 2 * DBL_EPSILON, "phi -> f -> phi round trip (worst %.2g)", worst);
    double lp = bk_units_lp_of_kappa(bk_units_kappa_of_lp(5e-3, 300.0), 300.0);
    bkt_ok(close_rel(lp, 5e-3, 2), "lp -> kappa -> lp round trip (%.17g)", lp);
    /* a given kappa wins over lp; a given zeta_perp over 4 pi eta */
    bk_rod r2 = {.L = 20e-6, .kappa = 2.0e-23};
    bk_solvent s2 = {.eta = 1.0e-3, .T = 293.15, .zeta_perp = 0.05};
    st = bk_units_init(&u, &r2, &s2, &err);
    bkt_ok(st == BK_OK && u.kappa == 2.0e-23 && u.zeta_perp == 0.05 &&
               close_rel(u.tau_per_s, 2.0e-23 / 0.05, 1),
           "kappa and zeta_perp given: used as they are");
    /* 1 pN at kappa = 4.1e-21 * 1e-6 ... dimension check: f = kappa phi */
    bkt_ok(close_rel(bk_units_newtons(&u, 1e10), 2.0e-13, 2), "f = kappa phi in N");
    /* the thermal spectrum: Lambda = pi lp (3D), 2 pi lp (2D) */
    bk_eps0 sp = bk_eps0_thermal(17e-6);
    bkt_ok(close_rel(sp.Lambda / 3.14159265358979323846, 17e-6, 2) && sp.beta == 2.0,
           "thermal spectrum: Lambda = pi lp, beta = 2");
    sp = bk_eps0_thermal_dims(17e-6, 2);
    bkt_ok(close_rel(sp.Lambda / (2.0 * 3.14159265358979323846), 17e-6, 2) && sp.dims == 2,
           "thermal spectrum in 2D: Lambda = 2 pi lp");
}

static void test_invalid(void)
{
    bk_units u;
    bk_error err;
    struct {
        bk_rod r;
        bk_solvent s;
        const char *param;
    } rows[] = {
        {{.L = 0.0, .lp = 1e-6}, {.eta = 1e-3, .T = 300}, "L"},
        {{.L = -1.0, .lp = 1e-6}, {.eta = 1e-3, .T = 300}, "L"},
        {{.L = NAN, .lp = 1e-6}, {.eta = 1e-3, .T = 300}, "L"},
        {{.L = 1e-6, .kappa = 0.0, .lp = 0.0}, {.eta = 1e-3, .T = 300, .zeta_perp = 0}, "lp"},
        {{.L = 1e-6, .kappa = -1.0, .lp = 1e-6},
         {.eta = 1e-3, .T = 300, .zeta_perp = 0},
         "kappa"},
        {{.L = 1e-6, .kappa = 0.0, .lp = 1e-6}, {.eta = 0.0, .T = 300, .zeta_perp = 0}, "eta"},
        {{.L = 1e-6, .lp = 1e-6}, {.eta = 1e-3, .T = 0.0}, "T"},
        {{.L = 1e-6, .lp = 1e-6}, {.eta = 1e-3, .T = INFINITY}, "T"},
        {{.L = 1e-6, .kappa = 0.0, .lp = 1e-6},
         {.eta = 1e-3, .T = 300, .zeta_perp = -1.0},
         "zeta_perp"},
        {{.L = 1e-6, .lp = 1e-6}, {.eta = 1e-3, .T = 300, .zeta_hat = 1.5}, "zeta_hat"},
        {{.L = 1e-6, .lp = 1e-6}, {.eta = 1e-3, .T = 300, .zeta_hat = -0.1}, "zeta_hat"},
        {{.L = 1e-6, .lp = 1e-6}, {.eta = 1e-3, .T = 300, .rho = -1.0}, "rho"},
        {{.L = 1e-6, .lp = 1e-6, .d = -1e-9}, {.eta = 1e-3, .T = 300}, "d"},
        {{.L = 1e-6, .lp = 1e-6, .d = 2e-7}, {.eta = 1e-3, .T = 300}, "d"},
        {{.L = 1e-6, .lp = 1e-6, .d = NAN}, {.eta = 1e-3, .T = 300}, "d"},
    };
    for (size_t i = 0; i < sizeof rows / sizeof rows[0]; i++) {
        enum bk_status st = bk_units_init(&u, &rows[i].r, &rows[i].s, &err);
        bkt_ok(st == BK_EINVAL && strcmp(err.param, rows[i].param) == 0,
               "invalid row %zu: BK_EINVAL naming %s (got %d, %s)", i, rows[i].param, st,
               err.param);
    }
}

int main(void)
{
    bk_library_init();
    test_values();
    test_invalid();
    return bkt_done("test_units");
}
