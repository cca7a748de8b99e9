openapi: 3.1.0
info:
  title: buckled — /tension and /scene (issue 6), to be merged into openapi.yaml
  version: 0.1.0
  summary: The general adiabatic solver for free rods of finite length, and scenes in SI units.
  description: |
    The parts of the HTTP contract that issue 6 adds: `GET /tension` (the
    whole-rod profile of the adiabatic solver, reduced units) and
    `POST /scene` (a rod in physical units, computed only as far as the
    requested observables need).  The command-line tool prints the same
    bodies: `buckle tension spectrum=thermal lp=1 L=10 tau=1 n=5`,
    `buckle scene docs/scene-actin.json`.

    Physics (paper Sec. adiabatic_approximation): Φ'' = ζ̂ I(Φ, τ),
    I = ∫ ε⁰(q) [exp(2q²(Φ − q²τ)) − 1] dq on 0 ≤ s ≤ L, Φ(0) = Φ(L) = 0,
    ζ̂ = 1/2; φ = ∂Φ/∂τ is the coarse-grained tension (φ > 0 compressive).
    Reduced units (DESIGN 1): τ = κt/ζ⊥ (a length⁴), φ = f/κ (length⁻²).
    In `/scene` lengths are metres, times seconds, forces newtons:
    κ = lp k_B T (k_B = 1.380649e-23 J/K exactly), ζ⊥ = 4πη unless given,
    τ = κt/ζ⊥ (m⁴), f = κφ (N).

    Tolerances are relative: to the mid-rod values Φ(L/2), φ(L/2) for a
    profile, to the value itself for a scalar; `tol` in [1e-15, 0.1].
    Every number comes with an error estimate; nothing is ever NaN or Inf.
  license:
    name: MIT
    identifier: MIT
servers:
  - url: http://127.0.0.1:8080
    description: buckled with its defaults
security: []
tags:
  - name: profiles
    description: Tension profiles of free rods (Secs. adiabatic_approximation, ess, ass, term-rel, simulation).

paths:
  /tension:
    get:
      tags: [profiles]
      operationId: getTension
      summary: Whole-rod tension profile of a free rod of length L (reduced units)
      description: |
        Solves Eq. classical-mech-ode-for-Phi on [0, L] for the spectrum
        ε⁰(q) by the energy integral (the symmetric solution has its
        turning point at s = L/2) and differentiates it analytically in τ.
        Spectra: `power` ε⁰ = Λ^{1−β} q^−β (optional cutoffs qmin, qmax;
        β ≤ 1 needs qmax, β ≥ 3 needs qmin, β < 5), `thermal` (β = 2,
        Λ = π lp/2), `table` (points q, ε⁰, log-log interpolation, zero
        outside [q₁, qₙ]).  `modes=discrete` sums over q_n = nπ/L instead of
        integrating (power and thermal).  The grid is `s=a,b,c` or `n` points
        uniform on [0, L].  Also returned: the bulk values, λ (Eq.
        lambda-beta for 1 < β < 3, Eq. b-of-t for β ≤ 1, else λ² = 2Φ_b/(ζ̂|I(0,τ)|);
        see `lambda_def`), τ_f (λ(τ_f) = L, Eq. tension-rel-time; null with
        `tau_f_detail` if there is no root), δR∥ = 2Φ'(0)/ζ̂ (Eqs.
        del-r-exact, rparsum) and δR_G∥ (Eq. dtrg2).
      parameters:
        - name: spectrum
          in: query
          required: true
          description: Kind of initial spectrum.
          schema: {type: string, enum: [power, thermal, table]}
          example: power
        - name: beta
          in: query
          description: Exponent β of `spectrum=power` (required there, refused otherwise).
          schema: {type: number}
          example: 2
        - name: Lambda
          in: query
          description: Length Λ of `spectrum=power` (refused otherwise), > 0.
          schema: {type: number, exclusiveMinimum: 0, default: 1}
        - name: lp
          in: query
          description: Persistence length of `spectrum=thermal` (required there), > 0.
          schema: {type: number, exclusiveMinimum: 0}
        - name: q
          in: query
          description: Wave numbers of `spectrum=table`, increasing, > 0 (with `eps`, same length, at least 2).
          style: form
          explode: false
          schema: {type: array, minItems: 2, maxItems: 10000, items: {type: number, exclusiveMinimum: 0}}
        - name: eps
          in: query
          description: ε⁰ at each `q` of `spectrum=table`, > 0.
          style: form
          explode: false
          schema: {type: array, minItems: 2, maxItems: 10000, items: {type: number, exclusiveMinimum: 0}}
        - name: qmin
          in: query
          description: Lower cutoff of `power` or `thermal` (0 = none; e.g. π/L).
          schema: {type: number, minimum: 0, default: 0}
        - name: qmax
          in: query
          description: Upper cutoff q_N of `power` or `thermal` (0 = none).
          schema: {type: number, minimum: 0, default: 0}
        - name: modes
          in: query
          description: Integral over q (the paper's equation) or the sum over the modes q_n = nπ/L.
          schema: {type: string, enum: [continuum, discrete], default: continuum}
        - name: L
          in: query
          required: true
          description: Rod length, > 0.
          schema: {type: number, exclusiveMinimum: 0}
          example: 10
        - name: tau
          in: query
          required: true
          description: Time τ = κt/ζ⊥, > 0 (1e-300 ≤ τ ≤ 1e300).
          schema: {type: number, exclusiveMinimum: 0}
          example: 1
        - name: s
          in: query
          description: Arc lengths in [0, L], any order (1 to 10000 values); instead of `n`.
          style: form
          explode: false
          schema: {type: array, minItems: 1, maxItems: 10000, items: {type: number, minimum: 0}}
        - name: n
          in: query
          description: Points of the uniform grid on [0, L] (without `s`).
          schema: {type: integer, minimum: 2, maximum: 100000, default: 201}
        - name: tol
          in: query
          description: Relative tolerance.
          schema: {type: number, minimum: 1.0e-15, maximum: 0.1, default: 1.0e-10}
        - name: format
          in: query
          description: '`csv`: a header row `s,Phi,phi` and one row per point.'
          schema: {type: string, enum: [json, csv], default: json}
      responses:
        '200':
          description: The profile and its scalars.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Tension'}
              example:
                spectrum: {kind: thermal, beta: 2, Lambda: 1.5707963267948966, lp: 1, qmin: 0, qmax: 0, modes: continuum}
                L: 10
                tau: 1
                s: [0, 2.5, 5, 7.5, 10]
                Phi: [0, 0.6715692509647849, 0.7441633266160766, 0.6715692509647849, 0]
                phi: [0, 0.30976584948422387, 0.3606437717905774, 0.30976584948422387, 0]
                Phi_err: [0, 7.5e-14, 2.4e-14, 7.5e-14, 0]
                phi_err: [0, 6.9e-13, 4.2e-13, 6.9e-13, 0]
                Phi_bulk: 0.7649508673897594
                phi_bulk: 0.3824754336948797
                Phi_mid: 0.7441633266160766
                phi_mid: 0.3606437717905774
                alpha_bulk: 0.1462874573800863
                Q_bulk: 0.6184459828431903
                lambda: 1.772453850905516
                lambda_def: lambda-beta
                lambda_over_L: 0.1772453850905516
                tau_f: 1026598.2254684344
                delta_R: 2.472013092982926
                delta_RG: 0.4038863371663984
                Phi_prime_0: 0.6180032732457313
                ends_independent: false
                mid_deficit: 0.0272
                regime: II
                errors: {Phi_bulk: 1.0e-15, phi_bulk: 5.0e-16, Phi_mid: 2.4e-14, phi_mid: 4.2e-13, lambda: 1.0e-15, tau_f: 1.0e-9, delta_R: 1.0e-14, delta_RG: 2.0e-15, Phi_prime_0: 3.0e-15}
                accuracy: {tol: 1.0e-10, error_estimate: 2.0e-12}
            text/csv:
              schema: {type: string}
              example: "s,Phi,phi\n0,0,0\n5,0.74416332661607660,0.36064377179057740\n"
        '400': {$ref: '#/components/responses/BadRequest'}
        '404': {$ref: '#/components/responses/NotFound'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Overloaded'}
  /scene:
    post:
      tags: [profiles]
      operationId: postScene
      summary: A rod in physical units, computed only as far as the requested observables need
      description: |
        For every time the rod is classified — regime (`bulk power law`,
        `boundary layers`, `overlapping layers`, `terminal relaxation`
        after τ_f), type (I, II, ground; tables by the local exponent at
        q ~ τ^{−1/4}), modes (continuum or discrete) — and each effect is
        included or skipped by its estimated relative size (skipped when
        10 × size < tol): `free ends`, `end interaction` (finite L),
        `discreteness` (q_n = nπ/L), `upper cutoff`, `lower cutoff`.  The
        cheapest method valid there is used: the bulk similarity amplitude
        √(α_β/τ), the type II boundary-layer similarity solution χ_β(s/λ_β),
        the bulk root of the continuum constraint, or the general adiabatic
        solver.  The response lists, per time, the effects included and
        skipped with the number that decided each (e.g. "lambda/L = 0.03:
        ends independent"), and checks of the theory's assumptions
        (weakly bending, length-scale separation Qλ ≫ 1).  A time that
        cannot be solved carries `error` instead of values; the request
        fails (422) only if no time can be solved.  `buckle scene FILE.json`
        prints the same body.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/SceneRequest'}
            examples:
              actin:
                summary: An actin filament in water at 20 °C (lp ≈ 17 µm, L = 10 µm)
                value:
                  rod: {L: 10.0e-6, lp: 17.0e-6}
                  solvent: {eta: 1.0e-3, T: 293.15}
                  initial: {spectrum: thermal}
                  times: [1.0e-6, 1.0e-5, 1.0e-4, 1.0e-3, 1.0e-2, 0.1, 1, 10]
                  observables: [tension_mid, lambda, delta_R, delta_RG]
                  tol: 1.0e-6
              microtubule:
                summary: A microtubule in water at 20 °C (lp ≈ 5 mm, L = 20 µm)
                value:
                  rod: {L: 20.0e-6, lp: 5.0e-3}
                  solvent: {eta: 1.0e-3, T: 293.15}
                  initial: {spectrum: thermal}
                  times: [1.0e-6, 1.0e-4, 1.0e-2, 1]
                  observables: [tension_mid, tension_profile, lambda, delta_R, delta_RG]
                  n: 5
                  tol: 1.0e-6
      responses:
        '200':
          description: The classified and solved times.
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Scene'}
              example:
                units: {L: 1.0e-5, kappa: 6.88053332395e-26, lp: 1.7e-5, T: 293.15, eta: 0.001, zeta_perp: 0.012566370614359173, zeta_par: 0.006283185307179587, zeta_hat: 0.5, tau_per_second: 5.475354448075758e-24}
                spectrum: {spectrum: thermal, beta: 2, Lambda: 2.6703537555513242e-5, lp: 1.7e-5, qmin: 0, qmax: 0}
                tol: 1.0e-6
                tau_f: {value: 1.2291498251558744e-23, error: 1.2e-36}
                t_f: {value: 2.244877179755629, error: 2.1e-13}
                lambda_def: lambda-beta
                stored_length: 0.11920139252039735
                observables: [tension_mid, lambda, delta_R, delta_RG]
                times:
                  - t: 1.0e-3
                    tau: 5.475354448075758e-27
                    regime: overlapping layers
                    type: II
                    beta_eff: 2
                    modes: discrete
                    method: general adiabatic solver (energy integral)
                    lambda_over_L: 0.38115439058992323
                    tau_over_tau_f: 0.000445
                    live_modes: 10.2
                    alpha_bulk: 0.1462874573800863
                    lambda: {value: 3.8115e-6, error: 1.0e-20}
                    tension_mid: {value: 2.1338786542390486e-13, error: 4.8e-27}
                    tension_bulk: {value: 2.61e-13, error: 1.0e-27}
                    delta_R: {value: 8.27e-8, error: 1.0e-21}
                    delta_RG: {value: 2.016e-8, error: 1.0e-21}
                    effects:
                      included:
                        - {effect: free ends, size: 0.51, criterion: 'lambda/L = 0.381: the boundary layers hold a share 2 ell D/(L psi_b) = 0.51 of int Phi ds; the profile and delta_R are end effects'}
                        - {effect: end interaction, size: 1.7, criterion: 'lambda/L = 0.381: the two boundary layers overlap (influence of the far end at L/2 ~ 1.7e+00); general solver on the finite rod'}
                        - {effect: discreteness, size: 0.035, criterion: 'pi tau^(1/4)/L = 0.0855, 10.2 live modes: discreteness ~ 3.5e-02 (x10 >= tol); summed over the modes q_n = n pi/L'}
                      skipped: []
                    checks:
                      - {assumption: weakly bending, holds: false, criterion: 'stored length int_{pi/L} eps0 dq = 0.119 >= 0.1 (Eq. wbLambda)'}
                      - {assumption: length-scale separation, holds: true, criterion: 'Q lambda = 3.6 > 3 (Eq. selfconsistency2: the adiabatic approximation)'}
        '400': {$ref: '#/components/responses/BadRequest'}
        '404': {$ref: '#/components/responses/NotFound'}
        '413':
          description: Request body too large (the daemon's --max-body-kb).
          content:
            application/problem+json:
              schema: {$ref: '#/components/schemas/Problem'}
        '422': {$ref: '#/components/responses/Unprocessable'}
        '503': {$ref: '#/components/responses/Overloaded'}

components:
  responses:
    BadRequest:
      description: 'Malformed, missing, unknown or invalid parameter or JSON member (`param` names it, e.g. `rod.L` or `rod` for an unknown member of rod); malformed JSON (`/problems/malformed-body`).'
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          example: {type: /problems/invalid-parameter, title: Invalid parameter, status: 400, detail: 'rod: 1 object item(s) left unpacked: color', param: rod}
    NotFound:
      description: No such endpoint.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    Unprocessable:
      description: Valid, but outside the solvable domain; the detail says why and what to ask instead.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          example: {type: /problems/outside-domain, title: Outside the solvable domain, status: 422, detail: 'beta = 0.5 <= 1 is type I: the stored length int eps0 dq diverges at large q; give an upper cutoff qmax (q_N)', param: qmax}
    Overloaded:
      description: Out of memory or too busy.
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
  schemas:
    Problem:
      type: object
      description: RFC 9457 problem details.
      required: [type, title, status, detail, param]
      properties:
        type: {type: string}
        title: {type: string}
        status: {type: integer}
        detail: {type: string}
        param: {type: [string, 'null']}
    NumberArray:
      type: array
      items: {type: number}
    Accuracy:
      type: object
      required: [tol, error_estimate]
      properties:
        tol: {type: number}
        error_estimate: {type: number, description: 'Largest relative error estimate.'}
    TensionSpectrum:
      type: object
      required: [kind, modes]
      properties:
        kind: {type: string, enum: [power, thermal, table]}
        beta: {type: number}
        Lambda: {type: number}
        lp: {type: number}
        qmin: {type: number}
        qmax: {type: number}
        q: {$ref: '#/components/schemas/NumberArray'}
        eps: {$ref: '#/components/schemas/NumberArray'}
        modes: {type: string, enum: [continuum, discrete]}
    Tension:
      type: object
      required: [spectrum, L, tau, s, Phi, phi, Phi_err, phi_err, Phi_bulk, phi_bulk, Phi_mid, phi_mid, lambda, lambda_def, tau_f, delta_R, delta_RG, errors, accuracy]
      properties:
        spectrum: {$ref: '#/components/schemas/TensionSpectrum'}
        L: {type: number}
        tau: {type: number}
        s: {$ref: '#/components/schemas/NumberArray'}
        Phi: {$ref: '#/components/schemas/NumberArray'}
        phi: {$ref: '#/components/schemas/NumberArray'}
        Phi_err: {$ref: '#/components/schemas/NumberArray'}
        phi_err: {$ref: '#/components/schemas/NumberArray'}
        Phi_bulk: {type: number, description: 'Bulk value (L → ∞), root of I(Φ, τ) = 0.'}
        phi_bulk: {type: number, description: '√(α_β/τ) for a power law without cutoffs, 1 < β < 3.'}
        Phi_mid: {type: number}
        phi_mid: {type: number}
        alpha_bulk: {type: number, description: 'Φ_b²/(4τ).'}
        Q_bulk: {type: number, description: '√(Φ_b/(2τ)).'}
        lambda: {type: number}
        lambda_def: {type: string, enum: [lambda-beta, b-of-t, general]}
        lambda_over_L: {type: number}
        tau_f: {type: [number, 'null']}
        tau_f_detail: {type: string}
        delta_R: {type: number, description: 'δR∥ = 2Φ′(0)/ζ̂ = −∫₀ᴸ I(Φ(s), τ) ds.'}
        delta_RG: {type: number, description: 'δR_G∥ = 2√3/(ζ̂L²) · 2∫₀ᴸ Φ ds (Eq. dtrg2, leading order).'}
        Phi_prime_0: {type: number}
        ends_independent: {type: boolean}
        mid_deficit: {type: number, description: '(Φ_b − Φ(L/2))/Φ_b.'}
        regime: {type: [string, 'null'], enum: [I, II, ground, null]}
        errors:
          type: object
          additionalProperties: {type: [number, 'null']}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    SceneRequest:
      type: object
      required: [rod, solvent, initial, times, observables]
      additionalProperties: false
      properties:
        rod:
          type: object
          additionalProperties: false
          required: [L]
          properties:
            L: {type: number, exclusiveMinimum: 0, description: 'Contour length, m.'}
            lp: {type: number, exclusiveMinimum: 0, description: 'Persistence length, m (or kappa).'}
            kappa: {type: number, exclusiveMinimum: 0, description: 'Bending stiffness, J m (or lp).'}
        solvent:
          type: object
          additionalProperties: false
          required: [eta, T]
          properties:
            eta: {type: number, exclusiveMinimum: 0, description: 'Viscosity, Pa s.'}
            T: {type: number, exclusiveMinimum: 0, description: 'Temperature, K.'}
            zeta_perp: {type: number, exclusiveMinimum: 0, description: 'Transverse friction per length, Pa s; default 4πη.'}
        initial:
          oneOf:
            - type: object
              description: 'Thermal contour (β = 2, Λ = π lp/2); without lp the rod''s own persistence length.'
              additionalProperties: false
              required: [spectrum]
              properties:
                spectrum: {const: thermal}
                lp: {type: number, exclusiveMinimum: 0}
                qmin: {type: number, minimum: 0}
                qmax: {type: number, minimum: 0}
            - type: object
              description: 'ε⁰ = Λ^{1−β} q^−β, q in 1/m, Λ in m.'
              additionalProperties: false
              required: [spectrum, beta, Lambda]
              properties:
                spectrum: {const: power}
                beta: {type: number}
                Lambda: {type: number, exclusiveMinimum: 0}
                qmin: {type: number, minimum: 0}
                qmax: {type: number, minimum: 0}
            - type: object
              description: Points q (1/m, increasing) and ε⁰ (m).
              additionalProperties: false
              required: [spectrum, q, eps]
              properties:
                spectrum: {const: table}
                q: {type: array, minItems: 2, maxItems: 100000, items: {type: number, exclusiveMinimum: 0}}
                eps: {type: array, minItems: 2, maxItems: 100000, items: {type: number, exclusiveMinimum: 0}}
        times:
          type: array
          description: Times in seconds.
          minItems: 1
          maxItems: 10000
          items: {type: number, exclusiveMinimum: 0}
        observables:
          type: array
          minItems: 1
          items: {type: string, enum: [tension_mid, tension_profile, lambda, delta_R, delta_RG]}
        n: {type: integer, minimum: 2, maximum: 100000, default: 21, description: 'Points of a tension profile on [0, L].'}
        tol: {type: number, minimum: 1.0e-15, maximum: 0.1, default: 1.0e-8, description: 'Relative tolerance.'}
    Value:
      type: object
      required: [value, error]
      properties:
        value: {type: number}
        error: {type: number}
    Effect:
      type: object
      required: [effect, size, criterion]
      properties:
        effect: {type: string, enum: [free ends, end interaction, discreteness, upper cutoff, lower cutoff]}
        size: {type: number, description: 'Estimated relative size (skipped when 10 × size < tol).'}
        criterion: {type: string}
    SceneTime:
      type: object
      required: [t, tau]
      properties:
        t: {type: number}
        tau: {type: number}
        error:
          type: object
          description: Present instead of the values when this time cannot be solved.
          properties:
            type: {type: string}
            detail: {type: string}
        regime: {type: string, enum: [bulk power law, boundary layers, overlapping layers, terminal relaxation]}
        type: {type: string, enum: [I, II, ground]}
        beta_eff: {type: number}
        modes: {type: string, enum: [continuum, discrete]}
        method: {type: string}
        lambda_over_L: {type: number}
        tau_over_tau_f: {type: number}
        live_modes: {type: number}
        alpha_bulk: {type: number}
        lambda: {$ref: '#/components/schemas/Value'}
        tension_mid: {$ref: '#/components/schemas/Value'}
        tension_bulk: {$ref: '#/components/schemas/Value'}
        tension_profile:
          type: object
          properties:
            s: {$ref: '#/components/schemas/NumberArray'}
            f: {$ref: '#/components/schemas/NumberArray'}
            f_err: {$ref: '#/components/schemas/NumberArray'}
        delta_R: {$ref: '#/components/schemas/Value'}
        delta_RG: {$ref: '#/components/schemas/Value'}
        effects:
          type: object
          properties:
            included: {type: array, items: {$ref: '#/components/schemas/Effect'}}
            skipped: {type: array, items: {$ref: '#/components/schemas/Effect'}}
        checks:
          type: array
          items:
            type: object
            properties:
              assumption: {type: string}
              holds: {type: boolean}
              criterion: {type: string}
    Scene:
      type: object
      required: [units, spectrum, tol, tau_f, t_f, lambda_def, stored_length, observables, times]
      properties:
        units:
          type: object
          properties:
            L: {type: number}
            kappa: {type: number}
            lp: {type: number}
            T: {type: number}
            eta: {type: number}
            zeta_perp: {type: number}
            zeta_par: {type: number}
            zeta_hat: {type: number}
            tau_per_second: {type: number}
        spectrum: {type: object}
        tol: {type: number}
        tau_f: {oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}]}
        t_f: {oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}]}
        lambda_def: {type: string}
        stored_length: {type: number, description: 'int_{π/L} ε⁰ dq: the weakly bending parameter.'}
        observables: {type: array, items: {type: string}}
        times: {type: array, items: {$ref: '#/components/schemas/SceneTime'}}
