/* SPDX-License-Identifier: GPL-3.0-or-later */
/* regime.h — internal: the one home of the regime bounds beta = 1 and
 * beta = 3 (paper Secs. qual and ess; DESIGN 1.1).  bk_regime_of
 * (similarity.h) returns this, and every regime test of the core calls it
 * rather than writing the bounds out.  Inline, so that numeric/ (fbeta.c)
 * needs no link to the similarity module. */
#ifndef BUCKLE_REGIME_H
#define BUCKLE_REGIME_H

#include <math.h>

#include "buckle/similarity.h"

/* BK_REGIME_I for beta <= 1, BK_REGIME_II for 1 < beta < 3,
 * BK_REGIME_GROUND for beta >= 3 (and NaN). */
static inline enum bk_regime bkp_regime_of(double beta)
{
    return beta <= 1.0 ? BK_REGIME_I : beta < 3.0 ? BK_REGIME_II : BK_REGIME_GROUND;
}

/* beta for what needs 1 < beta < 3: BK_EINVAL if not finite, BK_EDOM
 * "beta = B is type I: <if_type_I>" or "beta = B is the ground state:
 * <if_ground>" outside. */
static inline enum bk_status bkp_check_regime_II(double beta, const char *if_type_I,
                                                 const char *if_ground, bk_error *err)
{
    if (!isfinite(beta))
        return bk_error_set(err, BK_EINVAL, "beta", "beta must be a finite number");
    if (bkp_regime_of(beta) == BK_REGIME_I)
        return bk_error_set(err, BK_EDOM, "beta", "beta = %.16g is type I: %s", beta, if_type_I);
    if (bkp_regime_of(beta) == BK_REGIME_GROUND)
        return bk_error_set(err, BK_EDOM, "beta", "beta = %.16g is the ground state: %s", beta,
                            if_ground);
    return BK_OK;
}

#endif
