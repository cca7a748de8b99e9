/* SPDX-License-Identifier: GPL-3.0-or-later */
/* energy.c — inversion of the energy-integral quadrature (energy.h). */
#include "energy.h"

#include <float.h>
#include <math.h>

enum bk_status bkp_energy_build(bkp_energy *E, double Y0, double k, bkp_panel_fn h, void *ctx,
                                const double *brk, int nbrk, double xitol, double *noise)
{
    E->Y0 = Y0;
    E->k = k;
    enum bk_status st = bkp_panels_build(&E->P, h, ctx, 0.0, Y0, brk, nbrk, xitol, noise);
    E->Itot = E->P.n > 0 ? E->P.cum[E->P.n] : 0.0;
    return st;
}

void bkp_energy_free(bkp_energy *E)
{
    bkp_panels_free(&E->P);
}

double bkp_energy_xi(const bkp_energy *E, double y)
{
    return log(E->Y0 / y) / E->k + E->Itot - bkp_panels_integral(&E->P, y);
}

/* xi as a function of s = ln y, and its derivative -(1/k + y h(y)) = -y/psi'. */
static double xi_of_s(const bkp_energy *E, double s, double *dxi)
{
    double y = exp(s);
    double lnY0 = log(E->Y0);
    *dxi = -(1.0 / E->k + y * bkp_panels_f(&E->P, y));
    return (lnY0 - s) / E->k + E->Itot - bkp_panels_integral(&E->P, y);
}

void bkp_energy_solve(const bkp_energy *E, double xi, double *y_out, double *speed,
                      double *xi_err, double *speed_err)
{
    double lnY0 = log(E->Y0);
    *xi_err = 0.0;
    *speed_err = 0.0;
    if (xi <= 0.0) {
        *y_out = E->Y0;
        *speed = 1.0 / (1.0 / (E->k * E->Y0) + bkp_panels_f(&E->P, E->Y0));
        *speed_err = *speed * *speed * bkp_panels_ftail(&E->P, E->Y0);
        return;
    }
    /* far out, xi ~ (lnY0 - s)/k + Itot: start there; below ln DBL_MIN the
     * distance y is no longer representable and psi is its bulk value */
    double s = lnY0 - E->k * (xi - E->Itot);
    if (s < log(DBL_MIN) - 1.0) {
        *y_out = 0.0;
        *speed = 0.0;
        return;
    }
    if (s > lnY0)
        s = lnY0;
    /* bracket [a, b] in s with xi(a) >= xi >= xi(b); xi decreases with s */
    double b = lnY0, a = s, d;
    for (int i = 0; i < 200; i++) {
        if (xi_of_s(E, a, &d) >= xi)
            break;
        a -= 1.0 + fabs(a - b);
    }
    double f = xi_of_s(E, s, &d) - xi;
    for (int it = 0; it < 100; it++) {
        if (f > 0.0)
            a = s;
        else
            b = s;
        double sn = s - f / d;
        if (!(sn > a && sn < b))
            sn = 0.5 * (a + b);
        double step = fabs(sn - s);
        s = sn;
        f = xi_of_s(E, s, &d) - xi;
        if (step <= 4.0 * DBL_EPSILON * fmax(1.0, fabs(s)) || f == 0.0)
            break;
    }
    double y = exp(s);
    *y_out = y;
    *speed = -y / d; /* d = dxi/ds = -y/psi' */
    /* psi' = y/(1/k + y h): an error dh in h moves it by psi'^2 dh */
    *speed_err = *speed * *speed * bkp_panels_ftail(&E->P, y) + 4.0 * DBL_EPSILON * *speed;
    /* the integral error accumulates from y to Y0: bounded by the total */
    *xi_err = E->P.err + fabs(f) + 4.0 * DBL_EPSILON * (fabs(xi) + fabs(lnY0 / E->k));
}

void bkp_profile_fill(bkp_point_fn f, const void *ctx, const bkp_energy *E, const double *xi,
                      size_t n, double *psi, double *dpsi, double *chi, bk_profile_info *info,
                      double *max_ep, double *max_ec)
{
    *max_ep = *max_ec = 0.0;
    for (size_t i = 0; i < n; i++) {
        double ps, sp, c, ep, ec;
        f(ctx, xi[i], &ps, &sp, &c, &ep, &ec);
        if (psi)
            psi[i] = ps;
        if (dpsi)
            dpsi[i] = sp;
        if (chi)
            chi[i] = c;
        *max_ep = fmax(*max_ep, ep);
        *max_ec = fmax(*max_ec, ec);
    }
    if (info) {
        info->err_psi = *max_ep;
        info->err_chi = *max_ec;
        info->evals = E->P.evals;
        info->panels = E->P.n;
    }
}
