/* SPDX-License-Identifier: GPL-3.0-or-later */
/* buckled — the HTTP/JSON daemon of buckle.
 *
 *   buckled [--bind ADDR] [--port N] [--threads N] [--cache-mb MB] ...
 *
 * serves GET /ENDPOINT?key=value with the body `buckle ENDPOINT key=value`
 * prints (src/api), plus /, /healthz, /metrics and /openapi.yaml (http.h).
 * Prints "buckled listening on ADDR:PORT" on stdout once it accepts.
 * SIGTERM or SIGINT: stop accepting, let in-flight requests finish (at most
 * --shutdown-timeout seconds), exit 0.  Exit 1 if it cannot start, 2 on a
 * bad option. */
#include <signal.h>
#include <stdio.h>
#include <string.h>
#include <sys/resource.h>

#include <jansson.h>

#include "buckle/buckle.h"

#include "config.h"
#include "http.h"

int main(int argc, char **argv)
{
    bks_config cfg;
    int r = bks_config_load(&cfg, argc, argv);
    if (r != 0)
        return r > 0 ? 0 : 2;

    /* Before any thread exists: jansson's hash seed (doc/threadsafety.rst;
     * 0 = from /dev/urandom, against hash flooding with POST bodies; bodies
     * stay identical because jansson >= 2.8 keeps insertion order), libbuckle's
     * start-up (bk_library_init: GSL's aborting error handler off; every
     * status is checked instead), and the signals
     * are blocked so that only sigwait below receives them. */
    json_object_seed(0);
    bk_library_init();
    signal(SIGPIPE, SIG_IGN);
    /* a relayed connection holds three descriptors (the client's socket and
     * both ends of its socketpair, gate.h): the soft limit up to the hard */
    struct rlimit nofile;
    if (getrlimit(RLIMIT_NOFILE, &nofile) == 0 && nofile.rlim_cur < nofile.rlim_max) {
        nofile.rlim_cur = nofile.rlim_max;
        setrlimit(RLIMIT_NOFILE, &nofile);
    }
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGTERM);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGHUP);  /* ignored: no log files to reopen (stderr only) */
    sigaddset(&set, SIGUSR1); /* ignored */
    sigaddset(&set, SIGUSR2); /* ignored */
    pthread_sigmask(SIG_BLOCK, &set, NULL);

    char err[256] = "";
    bks_server *s = bks_server_start(&cfg, err, sizeof err);
    if (s == NULL) {
        fprintf(stderr, "buckled: %s\n", err);
        return 1;
    }
    int v6 = strchr(cfg.bind, ':') != NULL;
    printf("buckled listening on %s%s%s:%u\n", v6 ? "[" : "", cfg.bind, v6 ? "]" : "",
           bks_server_port(s));
    fflush(stdout);

    int sig = 0;
    for (;;) {
        sigwait(&set, &sig);
        if (sig == SIGTERM || sig == SIGINT)
            break;
        fprintf(stderr, "buckled: %s ignored (SIGTERM or SIGINT stops)\n",
                sig == SIGHUP    ? "SIGHUP"
                : sig == SIGUSR1 ? "SIGUSR1"
                                 : "SIGUSR2");
    }
    fprintf(stderr, "buckled: %s: stopping (in-flight requests finish first)\n",
            sig == SIGINT ? "SIGINT" : "SIGTERM");
    bks_server_quiesce(s);
    int drained = bks_server_drain(s, (double)cfg.shutdown_timeout);
    if (drained != 0) {
        /* interrupt the computations still running: their requests get
         * their 422 within about a solver step, then the rest is closed */
        bks_server_cancel(s);
        drained = bks_server_drain(s, 1.0);
        fprintf(stderr, "buckled: requests still running after %ld s; %s\n", cfg.shutdown_timeout,
                drained == 0 ? "interrupted and answered" : "closing them");
    }
    bks_server_stop(s);
    fprintf(stderr, "buckled: stopped\n");
    return 0;
}
