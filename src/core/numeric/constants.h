/* SPDX-License-Identifier: GPL-3.0-or-later */
/* constants.h — internal: the one home of the mathematical constants that
 * libbuckle's core uses (pi and its powers to 21 digits, more than double
 * holds).  Module-private headers include this instead of their own copies. */
#ifndef BUCKLE_CONSTANTS_H
#define BUCKLE_CONSTANTS_H

#define BKP_PI 3.14159265358979323846  /* pi   */
#define BKP_PI2 9.86960440108935861883 /* pi^2 */
#define BKP_PI4 97.4090910340024372364 /* pi^4 */

#endif
