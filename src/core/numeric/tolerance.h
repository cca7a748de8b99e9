/* SPDX-License-Identifier: GPL-3.0-or-later */
/* tolerance.h — internal: validation of the tolerance every solver takes. */
#ifndef BUCKLE_TOLERANCE_H
#define BUCKLE_TOLERANCE_H

#include <math.h>

#include "buckle/status.h"

static inline enum bk_status bkp_check_tol(double tol, bk_error *err)
{
    if (!isfinite(tol) || !(tol >= BK_TOL_MIN && tol <= BK_TOL_MAX))
        return bk_error_set(err, BK_EINVAL, "tol",
                            "tol must be a number in [%g, %g] (relative accuracy asked)",
                            BK_TOL_MIN, BK_TOL_MAX);
    return BK_OK;
}

#endif
