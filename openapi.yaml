openapi: 3.1.0
info:
  title: buckled — overdamped stress relaxation in buckled rods
  version: 0.1.0
  summary: HTTP/JSON interface to libbuckle (DESIGN.md section 3).
  description: |
    Every computation is a `GET` with query parameters; the body is a pure
    function of the normalised query (parameter order, number spelling and
    defaults do not matter), so results are cached by the daemon and can be
    cached by clients: a `200` carries a strong `ETag` and
    `Cache-Control: public, max-age=31536000, immutable` (results do not
    change within a version), `If-None-Match` gives `304`.  Per-request facts
    are in headers only: `Cache-Status` (RFC 9211; `buckled; hit`,
    `buckled; fwd=miss; stored`, `buckled; fwd=miss; collapsed` when the
    request waited for an identical one), `Server-Timing`
    (`compute;dur=` milliseconds).  CORS: `Access-Control-Allow-Origin: *`.

    The command-line tool prints the same bodies: `buckle alpha beta=2`
    prints the body of `GET /alpha?beta=2`.

    Reduced units: τ = κt/ζ⊥, φ = f/κ, ζ̂ = 1/2; on the wire of `/bulk` and
    `/modes` the rod length is l = 1, φ₁ = (π/l)², τ₀ = l⁴.

    Tolerances: `tol` defaults to 1e-10 and may be chosen in [1e-15, 0.1];
    it is relative for α_β (`/alpha`, `/alpha/curve`) and absolute for the
    profiles ψ and χ, which are O(1).  Every result with a tolerance carries
    `accuracy{tol, error_estimate}`.

    Errors are RFC 9457 problems (`application/problem+json`): 400 for a
    malformed, missing, unknown or duplicated parameter; 422 for a valid
    request outside the solvable domain (the `detail` says why and what to
    ask instead); 404, 405, 413 (a request body on GET), 414 (request target
    longer than half the per-connection memory: 16 KiB by default), 503
    with `Retry-After` when overloaded.  Never 500.

    `+` in a query value means a space (form encoding): write `1e%2B3` or
    `1e3`, not `1e+3`.
  license:
    name: MIT
    identifier: MIT
servers:
  - url: http://127.0.0.1:8080
    description: buckled with its defaults
security: []
tags:
  - name: similarity
    description: Type II similarity amplitude α_β and exponents (Sec. similarity_solutions).
  - name: profiles
    description: Boundary layers of type I and type II (Secs. ass, ess).
  - name: confined
    description: Confined rod with discrete modes (Sec. lin).
  - name: amplification
    description: The amplification factor A(q, τ).
  - name: service
    description: Health, metrics, this document and the dashboard.

paths:
  /alpha:
    get:
      tags: [similarity]
      operationId: getAlpha
      summary: Similarity amplitude α_β of the type II bulk tension φ = √(α_β/τ)
      description: |
        Root of F_β(2√α) = 0 (Eq. nondimforce) for 1 < β < 3.  β ≤ 1 (type I)
        and β ≥ 3 (ground state) have no finite α_β: 422.
      parameters:
        - $ref: '#/components/parameters/betaRequired'
        - $ref: '#/components/parameters/tol'
        - $ref: '#/components/parameters/formatJson'
      responses:
        '200':
          $ref: '#/components/responses/Alpha'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /alpha/curve:
    get:
      tags: [similarity]
      operationId: getAlphaCurve
      summary: α_β and √α_β on a uniform grid of β
      parameters:
        - name: beta_min
          in: query
          description: First β of the grid; 1 < β_min.
          schema: {type: number, default: 1.01, exclusiveMinimum: 1}
        - name: beta_max
          in: query
          description: Last β of the grid; β_max < 3 and β_max ≥ β_min.
          schema: {type: number, default: 2.99, exclusiveMaximum: 3}
        - name: n
          in: query
          description: Number of grid points (β_min = β_max needs n = 1).
          schema: {type: integer, default: 100, minimum: 1, maximum: 10000}
        - $ref: '#/components/parameters/tol'
        - $ref: '#/components/parameters/formatArray'
      responses:
        '200':
          $ref: '#/components/responses/AlphaCurve'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /exponents:
    get:
      tags: [similarity]
      operationId: getExponents
      summary: Regime and scaling exponents for a spectrum exponent β
      description: |
        Tension −1/2; boundary layer δ_β = (3−β)/8; end-to-end ρ< = (β+1)/8
        (τ ≪ τ_f) and ρ> = (β−1)/4 (τ ≫ τ_f); type I: δ = ρ = 1/4.  The
        ground state (β ≥ 3) has no power laws: `exponents` is null.
      parameters:
        - $ref: '#/components/parameters/betaRequired'
        - $ref: '#/components/parameters/formatJson'
      responses:
        '200':
          $ref: '#/components/responses/Exponents'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /profile:
    get:
      tags: [profiles]
      operationId: getProfile
      summary: Boundary-layer profile ψ(ξ), χ(ξ) of type I or type II
      description: |
        Type II (1 < β < 3, Eqs. ode-chi, identify-alfa): ψ'' = F_β(ψ),
        ψ(0) = 0, ψ(∞) = 2√α_β, and √α_β χ = ψ/2 − δ_β ξ ψ'.  Type I
        (β < 1, Sec. ass; DESIGN 1.5 sign): ½ψ̂'' = ψ̂^−p e^{2α∞(ψ̂²−1)} − 1,
        χ = ψ̂ − ½ξψ̂'; for −1 < β < 1 a profile exists only for
        α∞ > α_c(β), reported as `alpha_c` and in the 422 otherwise.
        The grid is either `xi=a,b,c` or `xi_max=` with `n=` (uniform from 0),
        not both.
      parameters:
        - name: type
          in: query
          required: true
          description: Boundary-layer type.
          schema: {type: string, enum: ['I', 'II']}
        - $ref: '#/components/parameters/betaRequired'
        - name: alpha_inf
          in: query
          description: Bulk parameter α∞ = Φ∞²/(4τ); required for type I, refused for type II.
          schema: {type: number}
        - $ref: '#/components/parameters/tol'
        - name: xi
          in: query
          description: Comma-separated list of ξ ≥ 0 (1 to 10000 values).
          style: form
          explode: false
          schema:
            type: array
            minItems: 1
            maxItems: 10000
            items: {type: number, minimum: 0}
        - name: xi_max
          in: query
          description: End of the uniform grid 0 … ξ_max (without `xi`).
          schema: {type: number, default: 10, exclusiveMinimum: 0}
        - name: n
          in: query
          description: Points of the uniform grid (without `xi`).
          schema: {type: integer, default: 201, minimum: 2, maximum: 100000}
        - $ref: '#/components/parameters/formatArray'
      responses:
        '200':
          $ref: '#/components/responses/Profile'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /bulk:
    get:
      tags: [confined]
      operationId: getBulk
      summary: Confined rod with discrete modes — Φ(τ), φ(τ) and observables
      description: |
        Modes q_n = nπ (l = 1) with stored length ε⁰_n: `flat` (constant for
        n ≤ N), `power` (∝ n^−β up to N) or `peaked` (centred at n0 with
        width w).  Φ(τ) is fixed by conservation of stored length,
        Σ ε⁰_n [A(q_n,τ) − 1] = 0, and φ = Σ ε_n q_n⁴ / Σ ε_n q_n².  N may be
        as large as 10³⁰⁰ (decayed modes and the continuum limit are summed
        in closed form).  The τ grid is either `tau=a,b,c` or
        `tau_min=`, `tau_max=`, `n=` (logarithmic), not both.
      parameters:
        - $ref: '#/components/parameters/spectrum'
        - $ref: '#/components/parameters/N'
        - $ref: '#/components/parameters/spectrumBeta'
        - $ref: '#/components/parameters/n0'
        - $ref: '#/components/parameters/w'
        - name: tau
          in: query
          description: Comma-separated list of τ > 0.
          style: form
          explode: false
          schema:
            type: array
            minItems: 1
            maxItems: 10000
            items: {type: number, exclusiveMinimum: 0}
        - name: tau_min
          in: query
          description: First τ of the logarithmic grid (without `tau`).
          schema: {type: number, default: 1.0e-12, exclusiveMinimum: 0}
        - name: tau_max
          in: query
          description: Last τ of the logarithmic grid (without `tau`); ≥ tau_min.
          schema: {type: number, default: 1000}
        - name: n
          in: query
          description: Points of the logarithmic grid (without `tau`; tau_min = tau_max needs n = 1).
          schema: {type: integer, default: 200, minimum: 1, maximum: 100000}
        - $ref: '#/components/parameters/tol'
        - $ref: '#/components/parameters/formatArray'
      responses:
        '200':
          $ref: '#/components/responses/Bulk'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /modes:
    get:
      tags: [confined]
      operationId: getModes
      summary: Mode spectrum ε_n(τ)/ε⁰_n of the confined rod at one τ
      parameters:
        - $ref: '#/components/parameters/spectrum'
        - $ref: '#/components/parameters/N'
        - $ref: '#/components/parameters/spectrumBeta'
        - $ref: '#/components/parameters/n0'
        - $ref: '#/components/parameters/w'
        - name: tau
          in: query
          required: true
          description: Time τ > 0.
          schema: {type: number, exclusiveMinimum: 0}
        - name: rel_min
          in: query
          description: List the modes with ε_n ≥ rel_min · max ε.
          schema: {type: number, default: 1.0e-16, minimum: 1.0e-300, maximum: 1}
        - name: max_rows
          in: query
          description: At most this many rows; more carrying modes are sampled with a uniform stride in n.
          schema: {type: integer, default: 10000, minimum: 1, maximum: 10000}
        - $ref: '#/components/parameters/tol'
        - $ref: '#/components/parameters/formatArray'
      responses:
        '200':
          $ref: '#/components/responses/Modes'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /tension:
    get:
      tags: [profiles]
      operationId: getTension
      summary: Whole-rod tension profile of a free rod of length L (adiabatic solver), reduced units
      description: |
        Eq. classical-mech-ode-for-Phi on 0 ≤ s ≤ L with Φ(0) = Φ(L) = 0 for
        the initial spectrum ε⁰(q): `power` (ε⁰ = Λ^{1−β} q^−β), `thermal`
        (persistence length lp) or `table` (q and ε⁰ given point by point);
        the crossover time τ_f (λ(τ_f) = L; null with `tau_f_detail` when
        it has no root), δR∥ and R_G∥.  The grid is either `s=a,b,c` (in
        [0, L]) or `n=` points uniform on [0, L].
      parameters:
        - name: spectrum
          in: query
          required: true
          description: Kind of initial spectrum.
          schema: {type: string, enum: [power, thermal, table]}
        - name: beta
          in: query
          description: Exponent of the `power` spectrum (required there, refused otherwise).
          schema: {type: number}
        - name: Lambda
          in: query
          description: Length scale Λ of the `power` spectrum.
          schema: {type: number, default: 1}
        - name: lp
          in: query
          description: Persistence length of the `thermal` spectrum (required there), > 0.
          schema: {type: number, exclusiveMinimum: 0}
        - name: q
          in: query
          description: Wave numbers of the `table` spectrum (with `eps`, same length).
          style: form
          explode: false
          schema: {type: array, minItems: 1, maxItems: 10000, items: {type: number}}
        - name: eps
          in: query
          description: Stored length ε⁰ at each `q` of the `table` spectrum.
          style: form
          explode: false
          schema: {type: array, minItems: 1, maxItems: 10000, items: {type: number}}
        - name: qmin
          in: query
          description: Lower cutoff of a `power` or `thermal` spectrum (0 = none).
          schema: {type: number, default: 0}
        - name: qmax
          in: query
          description: Upper cutoff of a `power` or `thermal` spectrum (0 = none).
          schema: {type: number, default: 0}
        - name: modes
          in: query
          description: Continuum of modes or the discrete modes of the rod.
          schema: {type: string, enum: [continuum, discrete], default: continuum}
        - name: L
          in: query
          required: true
          description: Rod length, > 0.
          schema: {type: number, exclusiveMinimum: 0}
        - name: tau
          in: query
          required: true
          description: Time τ, > 0.
          schema: {type: number, exclusiveMinimum: 0}
        - name: s
          in: query
          description: Arc-length positions in [0, L] (1 to 10000 values).
          style: form
          explode: false
          schema: {type: array, minItems: 1, maxItems: 10000, items: {type: number, minimum: 0}}
        - name: n
          in: query
          description: Points of the uniform grid on [0, L] (without `s`).
          schema: {type: integer, default: 201, minimum: 2, maximum: 100000}
        - $ref: '#/components/parameters/tol'
        - $ref: '#/components/parameters/formatArray'
      responses:
        '200':
          $ref: '#/components/responses/Tension'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /amplification:
    get:
      tags: [amplification]
      operationId: getAmplification
      summary: Amplification factor A(u) = exp[2α u²(2 − u²)] on a grid of u = q/Q
      description: Eq. ampl-scalingform2; `log_A` is exact where `A` underflows to 0.
      parameters:
        - name: alpha
          in: query
          required: true
          description: α = τQ⁴ ≥ 0.
          schema: {type: number, minimum: 0}
        - name: u_max
          in: query
          description: End of the uniform grid 0 … u_max.
          schema: {type: number, default: 2, exclusiveMinimum: 0}
        - name: n
          in: query
          description: Grid points.
          schema: {type: integer, default: 201, minimum: 2, maximum: 100000}
        - $ref: '#/components/parameters/formatArray'
      responses:
        '200':
          $ref: '#/components/responses/Amplification'
        '304':
          $ref: '#/components/responses/NotModified'
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /scene:
    post:
      tags: [profiles]
      operationId: postScene
      summary: A rod in physical units (SI) — tension, λ, δR∥, R_G∥ at given times
      description: |
        The one endpoint with a JSON request body (`buckle scene FILE.json`
        prints the same body).  The rod (length and persistence length or
        bending stiffness), the solvent (viscosity, temperature) and the
        initial spectrum (thermal, power law or a table) are given in SI
        units; each requested time is classified (regime, boundary-layer
        type, discrete or continuum modes, which effects matter) and solved.
        The result is a pure function of the body and is cached by its
        SHA-256.  Bodies over 1 MiB (--max-body-kb) get 413.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/SceneRequest'}
      responses:
        '200':
          description: The classified and solved times.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
            Cache-Status: {$ref: '#/components/headers/CacheStatus'}
            Server-Timing: {$ref: '#/components/headers/ServerTiming'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Scene'}
        '400':
          $ref: '#/components/responses/BadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /healthz:
    get:
      tags: [service]
      operationId: getHealth
      summary: Liveness
      responses:
        '200':
          description: The daemon is serving.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/json:
              schema: {$ref: '#/components/schemas/Health'}
        '304':
          $ref: '#/components/responses/NotModified'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '503':
          $ref: '#/components/responses/Overloaded'
  /metrics:
    get:
      tags: [service]
      operationId: getMetrics
      summary: Prometheus metrics (text exposition format 0.0.4)
      description: |
        `buckled_requests_total{endpoint,code}`,
        `buckled_request_duration_seconds` (histogram per endpoint),
        `buckled_requests_in_flight`, `buckled_connections_open`,
        `buckled_solver_calls_total` (computations, i.e. cache misses that
        ran libbuckle), `buckled_solver_seconds_total`,
        `buckled_cache_{hits,misses,collapsed,evictions,inserts,too_large}_total`,
        `buckled_cache_{entries,bytes,capacity_bytes}`.
      responses:
        '200':
          description: Current values.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            text/plain:
              schema: {type: string}
        '304':
          $ref: '#/components/responses/NotModified'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '503':
          $ref: '#/components/responses/Overloaded'
  /openapi.yaml:
    get:
      tags: [service]
      operationId: getOpenApi
      summary: This document
      responses:
        '200':
          description: The OpenAPI 3.1 description of buckled.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            application/yaml:
              schema: {type: string}
        '304':
          $ref: '#/components/responses/NotModified'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '503':
          $ref: '#/components/responses/Overloaded'
  /:
    get:
      tags: [service]
      operationId: getDashboard
      summary: Dashboard page
      description: A small HTML page that fetches /alpha/curve and /profile and draws them (plain JS and SVG).
      responses:
        '200':
          description: The page.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            text/html:
              schema: {type: string}
        '304':
          $ref: '#/components/responses/NotModified'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/ContentTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '503':
          $ref: '#/components/responses/Overloaded'

components:
  parameters:
    betaRequired:
      name: beta
      in: query
      required: true
      description: Exponent β of the stored-length spectrum ε⁰(q) ∝ q^−β.
      schema: {type: number}
    tol:
      name: tol
      in: query
      description: Requested accuracy (default 1e-10). Relative for α_β, the confined rod and /tension; for /profile absolute on χ (which runs from 0 to 1) and relative to ψ∞ on ψ. A request the solver cannot meet is a 422 tolerance-not-met whose detail gives the reachable figure.
      schema: {type: number, default: 1.0e-10, minimum: 1.0e-15, maximum: 0.1}
    formatJson:
      name: format
      in: query
      description: Only JSON (this endpoint has no arrays).
      schema: {type: string, enum: [json], default: json}
    formatArray:
      name: format
      in: query
      description: JSON, or CSV with a header row and one row per point.
      schema: {type: string, enum: [json, csv], default: json}
    spectrum:
      name: spectrum
      in: query
      required: true
      description: Shape of the initial stored-length spectrum ε⁰_n.
      schema: {type: string, enum: [flat, power, peaked]}
    N:
      name: N
      in: query
      required: true
      description: Modes n = 1 … floor(N); 1 ≤ N ≤ 1e300 (written e.g. `1e20`).
      schema: {type: number, minimum: 1, maximum: 1.0e+300}
    spectrumBeta:
      name: beta
      in: query
      description: Exponent of the `power` spectrum ε⁰_n ∝ n^−β (that spectrum only; any finite value).
      schema: {type: number}
    n0:
      name: n0
      in: query
      description: Centre mode of the `peaked` spectrum (that spectrum only; any finite value, the modes are 1 … N).
      schema: {type: number}
    w:
      name: w
      in: query
      description: Width of the `peaked` spectrum (that spectrum only).
      schema: {type: number, exclusiveMinimum: 0}

  headers:
    ETag:
      description: Strong validator, a hash of the body.
      schema: {type: string}
    CacheControl:
      description: '`public, max-age=31536000, immutable` for results; `no-store` or a short max-age for errors.'
      schema: {type: string}
    CacheStatus:
      description: RFC 9211, e.g. `buckled; hit` or `buckled; fwd=miss; stored`.
      schema: {type: string}
    ServerTiming:
      description: '`compute;dur=` milliseconds spent in libbuckle (0 on a hit).'
      schema: {type: string}
    RetryAfter:
      description: Seconds to wait before retrying.
      schema: {type: integer}
    Allow:
      description: The methods the resource answers.
      schema: {type: string}

  responses:
    Alpha:
      description: α_β with its exponents.
      headers: &resultHeaders
        ETag: {$ref: '#/components/headers/ETag'}
        Cache-Control: {$ref: '#/components/headers/CacheControl'}
        Cache-Status: {$ref: '#/components/headers/CacheStatus'}
        Server-Timing: {$ref: '#/components/headers/ServerTiming'}
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Alpha'}
    AlphaCurve:
      description: α_β on a grid of β.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/AlphaCurve'}
        text/csv:
          schema: {type: string, description: 'Columns beta,alpha,sqrt_alpha.'}
    Exponents:
      description: Regime and exponents.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Exponents'}
    Profile:
      description: The boundary-layer profile.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Profile'}
        text/csv:
          schema: {type: string, description: 'Columns xi,psi,psi_prime,chi and, for type II, sqrt_alpha_chi.'}
    Bulk:
      description: Time-integrated tension, tension and observables on the τ grid.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Bulk'}
        text/csv:
          schema: {type: string, description: 'Columns tau,Phi,phi,phi_over_phi1,Q,alpha,w2,dominant_mode (as present).'}
    Modes:
      description: The normalised mode spectrum at τ.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Modes'}
        text/csv:
          schema: {type: string, description: 'Columns n,q,eps,eps0,log_A.'}
    Tension:
      description: The tension profile and the rod's observables.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Tension'}
        text/csv:
          schema: {type: string, description: 'Columns s,Phi,phi.'}
    Amplification:
      description: A(u) and log A(u).
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Amplification'}
        text/csv:
          schema: {type: string, description: 'Columns u,A,log_A.'}
    NotModified:
      description: The client's copy (If-None-Match) is current; no body.
      headers:
        ETag: {$ref: '#/components/headers/ETag'}
    BadRequest:
      description: Malformed, missing, unknown or duplicated parameter.
      headers: &problemHeaders
        Cache-Control: {$ref: '#/components/headers/CacheControl'}
      content: &problemContent
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
    NotFound:
      description: No such resource.
      headers: *problemHeaders
      content: *problemContent
    MethodNotAllowed:
      description: Only GET, HEAD and OPTIONS (CORS preflight) are answered.
      headers:
        Allow: {$ref: '#/components/headers/Allow'}
        Cache-Control: {$ref: '#/components/headers/CacheControl'}
      content: *problemContent
    ContentTooLarge:
      description: The request carried a body (GET and HEAD take none).
      headers: *problemHeaders
      content: *problemContent
    UriTooLong:
      description: The request target is longer than the daemon accepts.
      headers: *problemHeaders
      content: *problemContent
    Unprocessable:
      description: Valid, but outside the solvable domain; `detail` says why and what to ask instead.
      headers: *problemHeaders
      content: *problemContent
    Overloaded:
      description: Too many open connections, or out of memory; retry later.
      headers:
        Retry-After: {$ref: '#/components/headers/RetryAfter'}
        Cache-Control: {$ref: '#/components/headers/CacheControl'}
      content: *problemContent

  schemas:
    Problem:
      type: object
      description: RFC 9457 problem details.
      required: [type, title, status, detail, param]
      additionalProperties: false
      properties:
        type:
          type: string
          pattern: '^/problems/[a-z0-9-]+$'
          description: 'Problem type, e.g. `/problems/invalid-parameter`, `/problems/outside-domain`.'
        title: {type: string, description: Short summary of the problem type.}
        status:
          type: integer
          enum: [400, 404, 405, 413, 414, 422, 503]
        detail: {type: string, description: What went wrong with this request.}
        param:
          type: [string, 'null']
          description: The query parameter at fault, if one is.
    Accuracy:
      type: object
      required: [tol, error_estimate]
      additionalProperties: false
      properties:
        tol: {type: number, description: The requested tolerance.}
        error_estimate: {type: number, minimum: 0, description: Estimated error (same sense as tol).}
    ExponentSet:
      type: [object, 'null']
      description: Scaling exponents; null in the ground state.
      required: [tension, boundary_layer, end_to_end_short, end_to_end_long]
      additionalProperties: false
      properties:
        tension: {type: number}
        boundary_layer: {type: number}
        end_to_end_short: {type: number}
        end_to_end_long: {type: number}
    Regime:
      type: string
      enum: ['I', 'II', 'ground']
    NumberArray:
      type: array
      items: {type: number}
    Alpha:
      type: object
      required: [beta, regime, alpha, sqrt_alpha, psi_inf, exponents, accuracy]
      additionalProperties: false
      properties:
        beta: {type: number}
        regime: {$ref: '#/components/schemas/Regime'}
        alpha: {type: number, exclusiveMinimum: 0, description: α_β.}
        sqrt_alpha: {type: number, exclusiveMinimum: 0}
        psi_inf: {type: number, exclusiveMinimum: 0, description: ψ∞ = 2√α_β.}
        exponents: {$ref: '#/components/schemas/ExponentSet'}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    AlphaCurve:
      type: object
      required: [beta, alpha, sqrt_alpha, accuracy]
      additionalProperties: false
      properties:
        beta: {$ref: '#/components/schemas/NumberArray'}
        alpha: {$ref: '#/components/schemas/NumberArray'}
        sqrt_alpha: {$ref: '#/components/schemas/NumberArray'}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    Exponents:
      type: object
      required: [beta, regime, exponents]
      additionalProperties: false
      properties:
        beta: {type: number}
        regime: {$ref: '#/components/schemas/Regime'}
        exponents: {$ref: '#/components/schemas/ExponentSet'}
    ProfileII:
      type: object
      required: [type, beta, alpha, sqrt_alpha, psi_inf, delta, psi_prime_0, xi, psi, psi_prime, chi,
                 sqrt_alpha_chi, accuracy]
      additionalProperties: false
      properties:
        type: {const: 'II'}
        beta: {type: number}
        alpha: {type: number, description: α_β.}
        sqrt_alpha: {type: number}
        psi_inf: {type: number, description: ψ∞ = 2√α_β.}
        delta: {type: number, description: δ_β = (3−β)/8.}
        psi_prime_0: {type: number, description: ψ'(0).}
        xi: {$ref: '#/components/schemas/NumberArray'}
        psi: {$ref: '#/components/schemas/NumberArray'}
        psi_prime: {$ref: '#/components/schemas/NumberArray'}
        chi: {$ref: '#/components/schemas/NumberArray'}
        sqrt_alpha_chi: {$ref: '#/components/schemas/NumberArray'}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    ProfileI:
      type: object
      required: [type, beta, alpha_inf, alpha_c, psi_prime_0, xi, psi, psi_prime, chi, accuracy]
      additionalProperties: false
      properties:
        type: {const: 'I'}
        beta: {type: number}
        alpha_inf: {type: number, description: α∞.}
        alpha_c: {type: number, description: 'Existence bound α_c(β) (0 where there is none).'}
        psi_prime_0: {type: number, description: ψ̂'(0).}
        xi: {$ref: '#/components/schemas/NumberArray'}
        psi: {$ref: '#/components/schemas/NumberArray'}
        psi_prime: {$ref: '#/components/schemas/NumberArray'}
        chi: {$ref: '#/components/schemas/NumberArray'}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    Profile:
      oneOf:
        - $ref: '#/components/schemas/ProfileII'
        - $ref: '#/components/schemas/ProfileI'
    Spectrum:
      type: object
      description: The spectrum as understood (normalised parameters), e.g. its kind, N, beta, n0, w.
      properties:
        type: {type: string, enum: [flat, power, peaked]}
        N: {type: number}
        beta: {type: number}
        n0: {type: number}
        w: {type: number}
    Bulk:
      type: object
      required: [spectrum, tau, Phi, phi, phi_over_phi1, Q, alpha, w2, dominant_mode, accuracy]
      properties:
        spectrum: {$ref: '#/components/schemas/Spectrum'}
        tau: {$ref: '#/components/schemas/NumberArray'}
        Phi: {$ref: '#/components/schemas/NumberArray'}
        phi: {$ref: '#/components/schemas/NumberArray'}
        phi_over_phi1: {$ref: '#/components/schemas/NumberArray'}
        Q: {$ref: '#/components/schemas/NumberArray'}
        alpha: {$ref: '#/components/schemas/NumberArray'}
        w2: {$ref: '#/components/schemas/NumberArray'}
        dominant_mode: {$ref: '#/components/schemas/NumberArray'}
        method:
          type: array
          description: Summation method per point.
          items: {type: string}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    Modes:
      type: object
      required: [n, q, eps]
      properties:
        spectrum: {$ref: '#/components/schemas/Spectrum'}
        tau: {type: number}
        Phi: {type: number}
        phi_over_phi1: {type: number}
        dominant_mode: {type: number}
        carrying: {type: number, description: Modes with ε_n ≥ rel_min · max ε.}
        stride: {type: number, description: 1 if every carrying mode is listed.}
        n: {$ref: '#/components/schemas/NumberArray'}
        q: {$ref: '#/components/schemas/NumberArray'}
        eps: {$ref: '#/components/schemas/NumberArray', description: ε_n(τ) as a fraction of the total stored length.}
        eps0: {$ref: '#/components/schemas/NumberArray'}
        log_A: {$ref: '#/components/schemas/NumberArray'}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    Tension:
      type: object
      required: [spectrum, L, tau, s, Phi, phi, accuracy]
      properties:
        spectrum: {$ref: '#/components/schemas/Spectrum'}
        L: {type: number}
        tau: {type: number}
        s: {$ref: '#/components/schemas/NumberArray'}
        Phi: {$ref: '#/components/schemas/NumberArray'}
        phi: {$ref: '#/components/schemas/NumberArray'}
        Phi_err: {$ref: '#/components/schemas/NumberArray'}
        phi_err: {$ref: '#/components/schemas/NumberArray'}
        Phi_bulk: {type: number}
        phi_bulk: {type: number}
        Phi_mid: {type: number}
        phi_mid: {type: number}
        alpha_bulk: {type: number}
        Q_bulk: {type: number}
        lambda: {type: number}
        lambda_def: {type: string}
        lambda_over_L: {type: number}
        tau_f: {type: [number, 'null'], description: 'Crossover time λ(τ_f) = L, null if there is no root.'}
        tau_f_detail: {type: string}
        delta_R: {type: number}
        delta_RG: {type: number}
        Phi_prime_0: {type: number}
        ends_independent: {type: boolean}
        mid_deficit: {type: number}
        regime: {type: [string, 'null'], description: 'I, II or ground; null where it is not defined (table spectra).'}
        errors:
          type: object
          description: Absolute error estimates of the scalars (null where the scalar is null).
          additionalProperties: {type: [number, 'null']}
        accuracy: {$ref: '#/components/schemas/Accuracy'}
    Amplification:
      type: object
      required: [alpha, u, A, log_A]
      additionalProperties: false
      properties:
        alpha: {type: number}
        u: {$ref: '#/components/schemas/NumberArray'}
        A: {$ref: '#/components/schemas/NumberArray'}
        log_A: {$ref: '#/components/schemas/NumberArray'}
    SceneRequest:
      type: object
      required: [rod, solvent, initial, times, observables]
      additionalProperties: false
      properties:
        rod:
          type: object
          description: '`L` (m) and `lp` (m) or `kappa` (J m).'
          properties:
            L: {type: number, exclusiveMinimum: 0}
            lp: {type: number, exclusiveMinimum: 0}
            kappa: {type: number, exclusiveMinimum: 0}
        solvent:
          type: object
          description: '`eta` (Pa s), `T` (K), optionally `zeta_perp` (Pa s).'
          properties:
            eta: {type: number, exclusiveMinimum: 0}
            T: {type: number, exclusiveMinimum: 0}
            zeta_perp: {type: number, exclusiveMinimum: 0}
        initial:
          type: object
          description: '{"spectrum": "thermal", [lp], [qmin], [qmax]} | {"spectrum": "power", beta, Lambda, ...} | {"spectrum": "table", q[], eps[]}.'
          required: [spectrum]
          properties:
            spectrum: {type: string, enum: [thermal, power, table]}
        times:
          type: array
          description: Times in seconds, each > 0.
          minItems: 1
          maxItems: 10000
          items: {type: number, exclusiveMinimum: 0}
        observables:
          type: array
          items: {type: string, enum: [tension_mid, tension_profile, lambda, delta_R, delta_RG]}
        n: {type: integer, default: 21, minimum: 2, maximum: 100000, description: Points of a profile.}
        tol: {type: number, default: 1.0e-8, description: Relative tolerance.}
    Scene:
      type: object
      required: [units, spectrum, tol, times]
      properties:
        units: {type: object}
        spectrum: {type: object}
        tol: {type: number}
        tau_f: {type: [object, 'null']}
        t_f: {type: [object, 'null']}
        lambda_def: {type: string}
        stored_length: {type: [object, number, 'null']}
        observables: {type: array}
        times:
          type: array
          items: {type: object}
    Health:
      type: object
      required: [status, version]
      additionalProperties: false
      properties:
        status: {const: ok}
        version: {type: string}
