/* SPDX-License-Identifier: GPL-3.0-or-later */
/* fuzz_simulate — the POST /simulate reader: arbitrary bytes as the JSON
 * body, read as the daemon reads it (its cost held against a budget of
 * BKF_DEADLINE seconds before anything is allocated, the run under the
 * interrupt hook); every input gets a well-formed 200, 400, 422 or 503
 * body within the per-input deadline. */
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    bkf_init();
    if (size > 65536)
        return 0;
    bk_response r;
    bk_api_options opt = {BKF_DEADLINE, NULL, NULL};
    BKF_UNDER_DEADLINE(bk_api_handle_json_ex("simulate", (const char *)data, size, &opt, &r));
    bkf_check(&r);
    if (r.status == 404)
        __builtin_trap();
    bk_response_clear(&r);
    return 0;
}
