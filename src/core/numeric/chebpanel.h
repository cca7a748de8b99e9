/* SPDX-License-Identifier: GPL-3.0-or-later */
/* chebpanel.h — internal: adaptive piecewise-Chebyshev approximation of a
 * smooth function on [a, b] and of its running integral.
 *
 * The interval is bisected until, on every panel, the last two Chebyshev
 * coefficients of an order-BKP_CHEB_ORDER fit (GSL gsl_cheb_init) are below
 * the share of the absolute integral tolerance that the panel may use.  The
 * boundary-layer solvers use it to turn the energy-integral quadrature
 * xi(psi) = int dpsi / psi'(psi) into a representation that can be inverted
 * cheaply at any number of points. */
#ifndef BUCKLE_CHEBPANEL_H
#define BUCKLE_CHEBPANEL_H

#include <stddef.h>

#include <gsl/gsl_chebyshev.h>

#include "buckle/status.h"

#define BKP_CHEB_ORDER 20
#define BKP_CHEB_MAXPAN 256

typedef struct bkp_panels {
    int n;                               /* number of panels              */
    double x[BKP_CHEB_MAXPAN + 1];       /* breakpoints x[0] = a ... b    */
    double cum[BKP_CHEB_MAXPAN + 1];     /* int_a^{x[i]} f                */
    double ftail[BKP_CHEB_MAXPAN];       /* fit error (tail) on panel i   */
    double fnoise[BKP_CHEB_MAXPAN];      /* largest noise of f on panel i */
    gsl_cheb_series *f[BKP_CHEB_MAXPAN]; /* f on panel i                  */
    gsl_cheb_series *F[BKP_CHEB_MAXPAN]; /* int_{x[i]}^x f on panel i     */
    double err;                          /* estimate of the integral error */
    size_t evals;                        /* evaluations of f              */
} bkp_panels;

typedef double (*bkp_panel_fn)(double x, void *ctx);

/* Build the panels of f on [a, b], starting from the breakpoints brk[0..nbrk-1]
 * strictly inside (a, b) (may be NULL/0), to absolute integral tolerance
 * abstol.  If noise is not NULL, f reports through it the absolute rounding
 * error of each value it returns (the builder sets *noise = 0 before each
 * call and f stores its error there): a panel whose Chebyshev tail is at
 * that noise level is accepted, since bisecting cannot improve it, and the
 * noise is counted in the error (its mean over the nodes in the integral).  Error model: the fit error of f on a panel is its tail
 * |c_n| + |c_{n-1}| plus the noise; the running integral of the truncated
 * terms T_n, T_{n-1} is smaller by a factor ~ 1/(n-2) (their integrals are
 * (T_{n+1}/(n+1) - T_{n-1}/(n-1))/2) and independent rounding errors at
 * the n+1 nodes average out, so ->err = sum w (tail/(n-2) + noise/sqrt(n+1)).
 * Statuses: BK_ENOMEM; BK_ETOL if BKP_CHEB_MAXPAN panels do not suffice
 * (the estimate in ->err is then the one reached); BK_ERANGE if f returns a
 * non-finite value.  bkp_panels_free() must be called in all cases. */
enum bk_status bkp_panels_build(bkp_panels *P, bkp_panel_fn f, void *ctx, double a, double b,
                                const double *brk, int nbrk, double abstol, double *noise);

/* Error of f(x) from the panels: the fit tail of its panel, and that plus
 * the largest noise on the panel. */
double bkp_panels_ftail(const bkp_panels *P, double x);
double bkp_panels_ferr(const bkp_panels *P, double x);

void bkp_panels_free(bkp_panels *P);

/* Index of the panel holding x (clamped to [a, b]). */
int bkp_panels_find(const bkp_panels *P, double x);

/* f(x) and int_a^x f from the panels. */
double bkp_panels_f(const bkp_panels *P, double x);
double bkp_panels_integral(const bkp_panels *P, double x);

#endif
