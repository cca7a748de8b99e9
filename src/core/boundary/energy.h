/* SPDX-License-Identifier: GPL-3.0-or-later */
/* energy.h — internal: the energy-integral quadrature shared by the type I
 * and type II boundary layers (DESIGN 1.4).
 *
 * With y = Y0 - psi the distance to the bulk value and psi'(y) > 0 the speed
 * from the energy integral, vanishing like k y at y -> 0,
 *     xi(y) = int_y^Y0 dy'/psi'(y') = (1/k) ln(Y0/y) + int_y^Y0 h,
 *     h(y) = 1/psi'(y) - 1/(k y)   (regular on [0, Y0]).
 * The caller supplies h; this module builds its panels and inverts xi(y). */
#ifndef BUCKLE_ENERGY_H
#define BUCKLE_ENERGY_H

#include "buckle/boundary.h"
#include "chebpanel.h"

typedef struct bkp_energy {
    double Y0;    /* y at the wall (psi = 0)                           */
    double k;     /* psi' ~ k y as y -> 0                              */
    double Itot;  /* int_0^Y0 h                                        */
    bkp_panels P; /* h on [0, Y0]                                      */
} bkp_energy;

/* Build the panels of h to absolute tolerance xitol on xi; noise as in
 * bkp_panels_build (may be NULL). */
enum bk_status bkp_energy_build(bkp_energy *E, double Y0, double k, bkp_panel_fn h, void *ctx,
                                const double *brk, int nbrk, double xitol, double *noise);
void bkp_energy_free(bkp_energy *E);

/* xi at distance y > 0 from the bulk value. */
double bkp_energy_xi(const bkp_energy *E, double y);

/* Inverse: y >= 0 with xi(y) = xi (y underflows to 0 far out) and the speed
 * psi' there.  Errors: *xi_err, of xi(y) in xi units (quadrature up to y and
 * root); *speed_err, of psi' from the fit error of h there (psi'^2 |dh|;
 * the caller adds the rounding noise of its own h at that point). */
void bkp_energy_solve(const bkp_energy *E, double xi, double *y, double *speed, double *xi_err,
                      double *speed_err);

/* One point xi of a profile: psi, psi', chi and the error estimates ep of
 * psi and ec of chi. */
typedef void (*bkp_point_fn)(const void *ctx, double xi, double *psi, double *dpsi, double *chi,
                             double *ep, double *ec);

/* The profile at xi[0..n-1] by f into psi[], dpsi[], chi[] (any may be
 * NULL); the largest error estimates into *max_ep, *max_ec and, if info is
 * not NULL, into its err_psi and err_chi, with evals and panels of E. */
void bkp_profile_fill(bkp_point_fn f, const void *ctx, const bkp_energy *E, const double *xi,
                      size_t n, double *psi, double *dpsi, double *chi, bk_profile_info *info,
                      double *max_ep, double *max_ec);

#endif
