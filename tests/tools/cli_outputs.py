#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""cli_outputs.py BUCKLE OUT SRC: runs the CLI (BUCKLE, e.g. build/src/cli/buckle)
on every reference case of SRC/tests/ref -- alpha, alpha/curve, exponents,
amplification, both profiles, bulk and modes of every confined case, tension
on every adiabatic case plus thermal, table and power variants -- and on 43
scenes (the fuzz corpus, docs/scene-*.json and a grid over L, lp and the
spectra), and writes each command, its exit status and its output to OUT.
For refactors that must not change behaviour: run it before and after and
compare the two files byte for byte (about 5 s).  Not a test by itself."""
import json, os, subprocess, sys
from collections import defaultdict
buckle, out, src = sys.argv[1:4]
ref = os.path.join(src, 'tests/ref')
def rows(name):
    for l in open(os.path.join(ref, name)):
        if l.strip() and not l.startswith('#'):
            yield l.split()
cmds = []
def q(ep, **kw): cmds.append([ep] + ['%s=%s' % kv for kv in kw.items()])
# alpha, alpha/curve, exponents, amplification
for r in rows('alpha.tsv'): q('alpha', beta=r[0])
for r in rows('alpha_c.tsv'): q('alpha', beta=r[0])
q('alpha/curve', beta_min=1.01, beta_max=2.99, n=50)
q('alpha/curve', beta_min=-3, beta_max=3, n=61)
for b in ('-2', '0', '1', '1.5', '2', '2.9', '3', '4'): q('exponents', beta=b)
for a in ('0.01', '1', '100'): q('amplification', alpha=a, n=21)
# profiles
p1 = defaultdict(list)
for r in rows('profile1.tsv'): p1[(r[0], r[1])].append(r[2])
for (b, a), xs in p1.items():
    q('profile', type='I', beta=b, alpha_inf=a, xi=','.join(xs))
p2 = defaultdict(list)
for r in rows('profile2.tsv'): p2[r[0]].append(r[1])
for b, xs in p2.items(): q('profile', type='II', beta=b, xi=','.join(xs))
# confined: bulk over every tau of a case, modes at a few
def conf(spec, key, taus):
    q('bulk', spectrum=spec, **dict(key), tau=','.join(taus))
    for t in taus[::max(1, len(taus) // 3)]:
        q('modes', spectrum=spec, **dict(key), tau=t, max_rows=50)
c = defaultdict(list)
for r in rows('confined_flat.tsv'): c[(('n_max', r[0]),)].append(r[1])
for k, t in c.items(): conf('flat', k, t)
c = defaultdict(list)
for r in rows('confined_power.tsv'): c[(('beta', r[0]), ('n_max', r[1]))].append(r[2])
for k, t in c.items(): conf('power', k, t)
c = defaultdict(list)
for r in rows('confined_peaked.tsv'): c[(('n0', r[0]), ('w', r[1]), ('n_max', r[2]))].append(r[3])
for k, t in c.items(): conf('peaked', k, t)
# tension: the adiabatic references, then thermal and table variants
c = defaultdict(set)
for r in rows('adiabatic.tsv'):
    c[tuple(r[1:7])].add(r[8])
for (b, qmin, qmax, modes, L, tau), ss in sorted(c.items()):
    s = sorted(float(x) for x in ss if float(x) >= 0)
    kw = dict(spectrum='power', beta=b, Lambda=1, zeta_hat=0.5, qmin=qmin, qmax=qmax,
              modes='hinged' if modes == '1' else 'continuum', L=L, tau=tau)
    if s: kw['s'] = ','.join('%.17g' % x for x in s)
    else: kw['n'] = 5
    q('tension', **kw)
for modes in ('continuum', 'free', 'hinged'):
    for dims in (2, 3):
        for tau in ('1e-8', '1e-4', '1', '100'):
            q('tension', spectrum='thermal', lp=1, L=10, tau=tau, n=5, modes=modes, dims=dims)
q('tension', spectrum='thermal', lp=1, L=10, tau=1, n=5, qmax=30, qmin=0.5, nk=20)
q('tension', spectrum='table', q='0.1,1,10,100', eps='1,0.1,0.01,0.001', L=10, tau='0.01', n=5)
q('tension', spectrum='power', beta=0.5, Lambda=1, L=10, tau='0.01', n=5)
q('tension', spectrum='power', beta=4, Lambda=1, L=10, tau='0.01', n=5)
q('tension', spectrum='power', beta=0.5, Lambda=1, L=10, tau='0.01', n=5, qmax=100)
q('tension', spectrum='power', beta=4, Lambda=1, L=10, tau='0.01', n=5, qmin=0.3)
q('tension', spectrum='power', beta=4, Lambda=1, L=10, tau='0.01', n=5, modes='hinged')
q('tension', spectrum='power', beta=2.5, Lambda=1, L=10, tau='1e-6,1e-3,1,1e3', n=5, modes='free')
# scenes: the corpus and docs scenes, then a grid over L/lp and times
scenes = []
for d in ('tests/fuzz/corpus/scene', 'docs'):
    for f in sorted(os.listdir(os.path.join(src, d))):
        if d == 'docs' and not f.startswith('scene-'): continue
        scenes.append(open(os.path.join(src, d, f)).read())
obs = ["tension_mid", "tension_profile", "lambda", "delta_R", "delta_RG"]
times = [10.0 ** e for e in range(-9, 4)]
for L in (1e-6, 1e-5, 1e-4):
    for lp in (1e-6, 1e-4, 1e-2):
        for init in ({"spectrum": "thermal"}, {"spectrum": "thermal", "dims": 2},
                     {"spectrum": "power", "beta": 1.5, "Lambda": 1e-6},
                     {"spectrum": "power", "beta": 0.5, "Lambda": 1e-6, "qmax": 1e8}):
            scenes.append(json.dumps({"rod": {"L": L, "lp": lp, "d": L / 1000},
                "solvent": {"eta": 1e-3, "T": 293.15}, "initial": init,
                "times": times, "observables": obs, "n": 5, "tol": 1e-6}))
with open(out, 'w') as o:
    for a in cmds:
        p = subprocess.run([buckle] + a, capture_output=True, text=True, timeout=300)
        o.write('$ %s\n[%d]\n%s%s\n' % (' '.join(a), p.returncode, p.stdout, p.stderr))
    for i, s in enumerate(scenes):
        p = subprocess.run([buckle, 'scene', '-'], input=s, capture_output=True, text=True,
                           timeout=300)
        o.write('$ scene #%d\n[%d]\n%s%s\n' % (i, p.returncode, p.stdout, p.stderr))
print(len(cmds), 'queries,', len(scenes), 'scenes')
