/* SPDX-License-Identifier: GPL-3.0-or-later */
/* sums.h — internal: the compensated and the Euler-Maclaurin sums that the
 * confined rod (its continuum limit and closed-form power sums) and the
 * adiabatic solver (its discrete modes) share; the one home of the
 * Euler-Maclaurin coefficients B_2k/(2k)!. */
#ifndef BUCKLE_SUMS_H
#define BUCKLE_SUMS_H

#include <math.h>

/* Neumaier's compensated summation: *s + *c is the running sum. */
static inline void bkp_neu(double *s, double *c, double x)
{
    double t = *s + x;
    if (fabs(*s) >= fabs(x))
        *c += (*s - t) + x;
    else
        *c += (x - t) + *s;
    *s = t;
}

#define BKP_EM_PMAX 10 /* Euler-Maclaurin corrections up to B_20 */

/* B_2k / (2k)!, k = 1 .. BKP_EM_PMAX (index 0 unused) */
extern const double bkp_em_coef[BKP_EM_PMAX + 1];

/* Euler-Maclaurin for sum_{n=A}^{B} n^p, relative to the integral
 * I = int_A^B x^p dx whose logarithm lI the caller gives: the sum is
 * I (1 + r) with the r returned (the two ends' halves and the B_2k
 * terms, compensated).  A > 0; B - A a whole number, B may be inf when
 * p < -1.  The series is asymptotic: A >~ 2|p| + 20 keeps its terms
 * falling fast.  It stops when a term is below 1e-19 (1 + |r|), at
 * BKP_EM_PMAX terms, or exactly when p is an integer >= 0; *last is the
 * size of the last term taken (the truncation error, relative to I). */
double bkp_em_power_rel(double p, double A, double B, double lI, double *last);

#endif
