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
    int n;                                /* number of panels              */
    double x[BKP_CHEB_MAXPAN + 1];        /* breakpoints x[0] = a ... b    */
    double cum[BKP_CHEB_MAXPAN + 1];      /* int_a^{x[i]} f                */
    gsl_cheb_series *f[BKP_CHEB_MAXPAN];  /* f on panel i                  */
    gsl_cheb_series *F[BKP_CHEB_MAXPAN];  /* int_{x[i]}^x f on panel i     */
    double err;                           /* estimate of the integral error */
    size_t evals;                         /* evaluations of f              */
} bkp_panels;

typedef double (*bkp_panel_fn)(double x, void *ctx);

/* Build the panels of f on [a, b], starting from the breakpoints brk[0..nbrk-1]
 * strictly inside (a, b) (may be NULL/0), to absolute integral tolerance
 * abstol.  Statuses: BK_ENOMEM; BK_ETOL if BKP_CHEB_MAXPAN panels do not
 * suffice (the estimate in ->err is then the one reached); BK_ERANGE if f
 * returns a non-finite value.  bkp_panels_free() must be called in all cases. */
enum bk_status bkp_panels_build(bkp_panels *P, bkp_panel_fn f, void *ctx, double a, double b,
                                const double *brk, int nbrk, double abstol);

void bkp_panels_free(bkp_panels *P);

/* Index of the panel holding x (clamped to [a, b]). */
int bkp_panels_find(const bkp_panels *P, double x);

/* f(x) and int_a^x f from the panels. */
double bkp_panels_f(const bkp_panels *P, double x);
double bkp_panels_integral(const bkp_panels *P, double x);

#endif
