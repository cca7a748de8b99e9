/* api_tension.c — /tension: the whole-rod profile of the adiabatic solver
 * (issue 6; libbuckle: buckle/adiabatic.h), reduced units.
 *
 *   /tension?spectrum=power&beta=&[Lambda=1]   | spectrum=thermal&lp=
 *            | spectrum=table&q=a,b,c&eps=a,b,c
 *            [&qmin=0&qmax=0] [&modes=continuum|discrete]
 *            &L=&tau=  &s=a,b,c | &n=201  [&tol=1e-10]
 *     -> spectrum{}, L, tau, s[], Phi[], phi[], Phi_err[], phi_err[],
 *        Phi_bulk, phi_bulk, Phi_mid, phi_mid, alpha_bulk, Q_bulk, lambda,
 *        lambda_def, lambda_over_L, tau_f (null if lambda(tau) = L has no
 *        root, with tau_f_detail), delta_R, delta_RG, Phi_prime_0,
 *        ends_independent, mid_deficit, regime, errors{}, accuracy{}
 *
 * accuracy.error_estimate: the largest relative error estimate over the
 * profile (relative to the mid-rod values) and the scalars.  CSV: s, Phi, phi.
 */
#include <math.h>
#include <stdlib.h>

#include "api_private.h"
#include "buckle/adiabatic.h"
#include "buckle/similarity.h"

typedef struct {
    bk_eps0 sp;
    double L, tau, tol;
    const double *s;
    size_t n;
} tension_params;

static int tension_parse(bkp_args *a, void *p)
{
    static const char *const kinds[] = {"power", "thermal", "table", NULL};
    static const char *const modes[] = {"continuum", "discrete", NULL};
    tension_params *tp = p;
    int kind, md;
    if (bkp_arg_enum(a, "spectrum", kinds, -1, &kind))
        return -1;
    if (kind == 0) {
        double beta, Lambda;
        if (bkp_arg_double_req(a, "beta", &beta) || bkp_arg_double(a, "Lambda", 1.0, &Lambda))
            return -1;
        tp->sp = bk_eps0_power(beta, Lambda);
    } else if (kind == 1) {
        double lp;
        if (bkp_arg_double_req(a, "lp", &lp))
            return -1;
        if (!(lp > 0.0))
            return bkp_arg_fail(a, "lp", "lp must be > 0");
        tp->sp = bk_eps0_thermal(lp);
    } else {
        double *q, *e;
        size_t nq, ne;
        int rq = bkp_arg_list(a, "q", &q, &nq);
        if (rq < 0)
            return -1;
        int re = bkp_arg_list(a, "eps", &e, &ne);
        if (re < 0)
            return -1;
        if (rq != 0 || re != 0)
            return bkp_arg_fail(a, rq != 0 ? "q" : "eps",
                                "spectrum=table needs q=a,b,c and eps=a,b,c");
        if (nq != ne)
            return bkp_arg_fail(a, "eps", "q and eps must have the same length (%zu and %zu)",
                                nq, ne);
        tp->sp = bk_eps0_table(q, e, nq);
    }
    if (kind != 0 && (bkp_arg_present(a, "beta") || bkp_arg_present(a, "Lambda")))
        return bkp_arg_fail(a, bkp_arg_present(a, "beta") ? "beta" : "Lambda",
                            "beta and Lambda belong to spectrum=power");
    if (kind != 1 && bkp_arg_present(a, "lp"))
        return bkp_arg_fail(a, "lp", "lp belongs to spectrum=thermal");
    if (kind != 2 && (bkp_arg_present(a, "q") || bkp_arg_present(a, "eps")))
        return bkp_arg_fail(a, bkp_arg_present(a, "q") ? "q" : "eps",
                            "q and eps belong to spectrum=table");
    if (kind != 2) {
        if (bkp_arg_double(a, "qmin", 0.0, &tp->sp.qmin) ||
            bkp_arg_double(a, "qmax", 0.0, &tp->sp.qmax))
            return -1;
    } else if (bkp_arg_present(a, "qmin") || bkp_arg_present(a, "qmax")) {
        return bkp_arg_fail(a, bkp_arg_present(a, "qmin") ? "qmin" : "qmax",
                            "a table spectrum is cut off at its first and last point");
    }
    if (bkp_arg_enum(a, "modes", modes, 0, &md))
        return -1;
    tp->sp.modes = md == 1 ? BK_EPS0_DISCRETE : BK_EPS0_CONTINUUM;
    if (bkp_arg_double_req(a, "L", &tp->L) || bkp_arg_double_req(a, "tau", &tp->tau) ||
        bkp_arg_tol(a, &tp->tol))
        return -1;
    if (!(tp->L > 0.0))
        return bkp_arg_fail(a, "L", "L must be > 0");
    if (!(tp->tau > 0.0))
        return bkp_arg_fail(a, "tau", "tau must be > 0");
    double *list;
    int r = bkp_arg_list(a, "s", &list, &tp->n);
    if (r < 0)
        return -1;
    if (r == 0) {
        if (bkp_arg_present(a, "n"))
            return bkp_arg_fail(a, "s", "give either s=a,b,c or n=, not both");
        for (size_t i = 0; i < tp->n; i++)
            if (list[i] < 0.0 || list[i] > tp->L)
                return bkp_arg_fail(a, "s", "s must lie in [0, L] (item %zu is %g)", i + 1,
                                    list[i]);
        tp->s = list;
        return 0;
    }
    long n;
    if (bkp_arg_long(a, "n", 201, 2, BKP_MAX_GRID, &n))
        return -1;
    double *g = bkp_args_alloc(a, (size_t)n * sizeof *g);
    if (g == NULL)
        return bkp_arg_fail(a, "n", "out of memory for n = %ld points", n);
    for (long i = 0; i < n; i++)
        g[i] = tp->L * (double)i / (double)(n - 1);
    g[n - 1] = tp->L;
    tp->s = g;
    tp->n = (size_t)n;
    return 0;
}

static void put_spectrum(bkp_out *o, const bk_eps0 *sp)
{
    static const char *const names[] = {"power", "thermal", "table"};
    json_t *j = json_object();
    bkp_set_str(o, j, "kind", names[sp->kind]);
    if (sp->kind == BK_EPS0_TABLE) {
        bkp_set_array(o, j, "q", sp->q, sp->n);
        bkp_set_array(o, j, "eps", sp->eps, sp->n);
    } else {
        bkp_set_real(o, j, "beta", sp->beta);
        bkp_set_real(o, j, "Lambda", sp->Lambda);
        if (sp->kind == BK_EPS0_THERMAL)
            bkp_set_real(o, j, "lp", 2.0 * sp->Lambda / 3.14159265358979323846);
        bkp_set_real(o, j, "qmin", sp->qmin);
        bkp_set_real(o, j, "qmax", sp->qmax);
    }
    bkp_set_str(o, j, "modes", sp->modes == BK_EPS0_DISCRETE ? "discrete" : "continuum");
    json_object_set_new(o->body, "spectrum", j);
}

static double rel(double err, double val)
{
    return val != 0.0 ? err / fabs(val) : err;
}

static void tension_compute(const void *p, bkp_out *o)
{
    const tension_params *tp = p;
    size_t n = tp->n;
    bk_error err;
    bk_adiabatic *a = bk_adiabatic_alloc();
    double *buf = malloc(4 * n * sizeof *buf);
    if (a == NULL || buf == NULL) {
        bk_adiabatic_free(a);
        free(buf);
        bkp_out_fail(o, BK_ENOMEM, NULL);
        return;
    }
    double *Phi = buf, *phi = buf + n, *Pe = buf + 2 * n, *fe = buf + 3 * n;
    double t0 = bkp_now();
    enum bk_status st = bk_adiabatic_solve(a, &tp->sp, tp->L, tp->tau, tp->tol, &err);
    bk_adiabatic_result r;
    bk_value rg = {0.0, 0.0}, tf = {0.0, 0.0};
    bk_error tferr;
    enum bk_status tfst = BK_OK;
    if (st == BK_OK)
        st = bk_adiabatic_profile(a, tp->s, n, Phi, phi, Pe, fe, &err);
    if (st == BK_OK)
        st = bk_adiabatic_get(a, &r, &err);
    if (st == BK_OK)
        st = bk_adiabatic_delta_RG(a, &rg, &err);
    if (st == BK_OK)
        tfst = bk_adiabatic_tau_f(&tp->sp, tp->L, fmax(tp->tol, 1e-12), &tf, &tferr);
    o->compute_seconds += bkp_now() - t0;
    if (st != BK_OK) {
        bkp_out_fail(o, st, &err);
        bk_adiabatic_free(a);
        free(buf);
        return;
    }
    json_t *b = o->body;
    put_spectrum(o, &tp->sp);
    bkp_set_real(o, b, "L", tp->L);
    bkp_set_real(o, b, "tau", tp->tau);
    bkp_set_array(o, b, "s", tp->s, n);
    bkp_set_array(o, b, "Phi", Phi, n);
    bkp_set_array(o, b, "phi", phi, n);
    bkp_set_array(o, b, "Phi_err", Pe, n);
    bkp_set_array(o, b, "phi_err", fe, n);
    bkp_set_real(o, b, "Phi_bulk", r.Phi_bulk.val);
    bkp_set_real(o, b, "phi_bulk", r.phi_bulk.val);
    bkp_set_real(o, b, "Phi_mid", r.Phi_mid.val);
    bkp_set_real(o, b, "phi_mid", r.phi_mid.val);
    bkp_set_real(o, b, "alpha_bulk", r.alpha_bulk);
    bkp_set_real(o, b, "Q_bulk", r.Q_bulk);
    bkp_set_real(o, b, "lambda", r.lambda.val);
    bkp_set_str(o, b, "lambda_def", bk_lambda_def_name(r.lambda_def));
    bkp_set_real(o, b, "lambda_over_L", r.lambda_over_L);
    if (tfst == BK_OK) {
        bkp_set_real(o, b, "tau_f", tf.val);
    } else {
        json_object_set_new(b, "tau_f", json_null());
        bkp_set_str(o, b, "tau_f_detail", tferr.msg);
    }
    bkp_set_real(o, b, "delta_R", r.delta_R.val);
    bkp_set_real(o, b, "delta_RG", rg.val);
    bkp_set_real(o, b, "Phi_prime_0", r.Phi_prime_0.val);
    json_object_set_new(b, "ends_independent", json_boolean(r.ends_independent));
    bkp_set_real(o, b, "mid_deficit", r.mid_deficit);
    if (tp->sp.kind == BK_EPS0_TABLE)
        json_object_set_new(b, "regime", json_null());
    else
        bkp_set_str(o, b, "regime",
                    bk_regime_name(tp->sp.beta <= 1.0  ? BK_REGIME_I
                                   : tp->sp.beta < 3.0 ? BK_REGIME_II
                                                       : BK_REGIME_GROUND));
    json_t *e = json_object();
    bkp_set_real(o, e, "Phi_bulk", r.Phi_bulk.err);
    bkp_set_real(o, e, "phi_bulk", r.phi_bulk.err);
    bkp_set_real(o, e, "Phi_mid", r.Phi_mid.err);
    bkp_set_real(o, e, "phi_mid", r.phi_mid.err);
    bkp_set_real(o, e, "lambda", r.lambda.err);
    if (tfst == BK_OK)
        bkp_set_real(o, e, "tau_f", tf.err);
    else
        json_object_set_new(e, "tau_f", json_null());
    bkp_set_real(o, e, "delta_R", r.delta_R.err);
    bkp_set_real(o, e, "delta_RG", rg.err);
    bkp_set_real(o, e, "Phi_prime_0", r.Phi_prime_0.err);
    json_object_set_new(b, "errors", e);
    double worst = 0.0;
    for (size_t i = 0; i < n; i++) {
        worst = fmax(worst, rel(Pe[i], r.Phi_mid.val));
        worst = fmax(worst, rel(fe[i], r.phi_mid.val));
    }
    worst = fmax(worst, rel(r.Phi_bulk.err, r.Phi_bulk.val));
    worst = fmax(worst, rel(r.phi_bulk.err, r.phi_bulk.val));
    worst = fmax(worst, rel(r.delta_R.err, r.delta_R.val));
    worst = fmax(worst, rel(rg.err, rg.val));
    worst = fmax(worst, rel(r.lambda.err, r.lambda.val));
    bkp_set_accuracy(o, tp->tol, worst);
    bk_adiabatic_free(a);
    free(buf);
}

static const char *const tension_cols[] = {"s", "Phi", "phi", NULL};
const bkp_endpoint bkp_ep_tension = {"tension", sizeof(tension_params), tension_parse,
                                     tension_compute, tension_cols};
