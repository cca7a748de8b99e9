/* SPDX-License-Identifier: GPL-3.0-or-later */
/* constants.h — internal: the one home of the mathematical constants that
 * libbuckle's core uses (pi and its powers to 21 digits, more than double
 * holds) and the bounds of double precision they meet.  Module-private
 * headers include this instead of their own copies. */
#ifndef BUCKLE_CONSTANTS_H
#define BUCKLE_CONSTANTS_H

#define BKP_PI 3.14159265358979323846  /* pi   */
#define BKP_PI2 9.86960440108935861883 /* pi^2 */
#define BKP_PI4 97.4090910340024372364 /* pi^4 */

/* exp(-x) is 0 in double for x > BKP_EXP_UNDERFLOW (the smallest subnormal
 * is 4.9e-324 = e^-744.4): a term exp(lf) with lf < -BKP_EXP_UNDERFLOW is
 * skipped as 0. */
#define BKP_EXP_UNDERFLOW 745.0
/* exp(x) for x <= BKP_EXP_CAP stays below DBL_MAX = e^709.78 with room for
 * a prefactor up to e^9: the cap of exponents that would overflow. */
#define BKP_EXP_CAP 700.0

/* the largest scaled wave number q~ = q tau^(1/4) whose mode amplitude
 * e^(-2 q~^4) has not underflowed: 2 q~^4 <= BKP_EXP_UNDERFLOW, q~ <=
 * (745/2)^(1/4) */
#define BKP_QT_MAX 4.393206012198697

#endif
