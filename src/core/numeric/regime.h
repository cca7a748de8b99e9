/* SPDX-License-Identifier: GPL-3.0-or-later */
/* regime.h — internal: the one home of the regime bounds beta = 1 and
 * beta = 3 (paper Secs. qual and ess; DESIGN 1.1).  bk_regime_of
 * (similarity.h) returns this, and every regime test of the core calls it
 * rather than writing the bounds out.  Inline, so that numeric/ (fbeta.c)
 * needs no link to the similarity module. */
#ifndef BUCKLE_REGIME_H
#define BUCKLE_REGIME_H

#include "buckle/similarity.h"

/* BK_REGIME_I for beta <= 1, BK_REGIME_II for 1 < beta < 3,
 * BK_REGIME_GROUND for beta >= 3 (and NaN). */
static inline enum bk_regime bkp_regime_of(double beta)
{
    return beta <= 1.0 ? BK_REGIME_I : beta < 3.0 ? BK_REGIME_II : BK_REGIME_GROUND;
}

#endif
