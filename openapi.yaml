openapi: 3.1.0
info:
  title: buckled — overdamped stress relaxation in buckled rods
  version: 0.1.0
  summary: HTTP/JSON interface to libbuckle (DESIGN.md section 3).
  description: |
    The API is versioned in its paths: `/v1/alpha`, `/v1/scene`, ...
    (`info.version` is the software version; what may change within v1 and
    what may not is the compatibility promise of docs/API.md).  The paths
    of before v1 (`/alpha?beta=2`, `POST /scene`) answer
    `308 Permanent Redirect` with `Location: /v1/...` (same query; 308
    keeps the method and body).  Every answer carries the header
    `Buckle-Version: 0.1.0 (API v1)`, and every JSON body a `meta` member
    (software, version, API, the normalised request); a CSV body says the
    same in its first comment line.

    Every computation but one is a `GET` with query parameters; the body is
    a pure function of the normalised query (parameter order, number
    spelling and defaults do not matter) and of the software version.  The
    exception, `POST /v1/scene`, takes a JSON body and is a pure function of
    that body (cached by its SHA-256).  Results are cached by the daemon and
    can be cached by clients: a `200` carries a strong `ETag` (a hash of the
    body, which names the software version, so an upgrade changes every
    ETag) and, on the versioned paths only,
    `Cache-Control: public, max-age=31536000, immutable`; `If-None-Match`
    gives `304`.  Per-request facts are in headers only: `Cache-Status`
    (RFC 9211; `buckled; hit`, `buckled; fwd=miss; stored`,
    `buckled; fwd=miss; collapsed` when the request waited for an
    identical one), `Server-Timing` (`compute;dur=` milliseconds).  CORS:
    `Access-Control-Allow-Origin: *`.

    Numbers are written in their shortest round-trip form (`1e-12`, not
    `9.9999999999999998e-13`): parsing one gives back the very double.
    A CSV body (`format=csv`) starts with `#` comment lines: the software,
    API and request, then one line per column with its meaning and unit;
    then a header row; a quantity with an error estimate has a `NAME_err`
    column next to it.  It is sent with
    `Content-Disposition: attachment; filename="buckle-ENDPOINT.csv"`.

    List parameters (`xi`, `tau`, `s`, `q`, `eps`) may be written
    comma-separated (`xi=0.5,1,2`) or repeated (`xi=0.5&xi=1&xi=2`, what
    `requests` and openapi-fetch send), or both; every other parameter must
    be given once.

    The command-line tool prints the same bodies: `buckle alpha beta=2`
    prints the body of `GET /alpha?beta=2`, `buckle scene FILE.json` the
    body of `POST /scene` with that file as its body.

    Reduced units: τ = κt/ζ⊥, φ = f/κ, ζ̂ = 1/2; on the wire of `/bulk` and
    `/modes` the rod length is l = 1, φ₁ = (π/l)², τ₀ = l⁴; `/tension`
    takes the rod length L in the same reduced units.  `/scene` is in SI
    units: lengths in m, times in s, forces in N (κ = lp k_B T with
    k_B = 1.380649e-23 J/K, ζ⊥ = 4πη unless given, τ = κt/ζ⊥ in m⁴,
    f = κφ).

    Tolerances: `tol` defaults to 1e-10 and may be chosen in [1e-15, 0.1];
    it is relative for α_β (`/alpha`, `/alpha/curve`), the confined rod
    (`/bulk`, `/modes`) and `/tension` (to the mid-rod values Φ(L/2),
    φ(L/2) for a profile), and absolute for the profiles ψ and χ, which
    are O(1).  Every result with a tolerance carries
    `accuracy{tol, error_estimate}`; `/scene` (relative `tol`, default
    1e-8 there) gives every number as `{value, error}` instead.

    Errors are RFC 9457 problems (`application/problem+json`), the same
    types for a query and a JSON body, and `param` names the parameter or
    member as the request wrote it (`beta`, `rod.L`, `initial.Lambda`):
    400 `missing-parameter`, `unknown-parameter` (the nearest known name is
    suggested: `Beta` → did you mean `beta`?), `duplicate-parameter`,
    `invalid-parameter` (malformed, or outside the bounds this document
    gives: `n_max=1e301`, `beta_min=1`); 422 for a valid request outside
    the solvable domain (the `detail` says why and what this endpoint can be
    asked instead), and for a number no double holds (`1e-400`, `1e400`:
    never silently made 0 or infinite); 404, 405, 413 (a request body on
    GET, or a body over `--max-body-kb`), 414 (request target longer than
    half the per-connection memory: 16 KiB by default), 503 with
    `Retry-After` when overloaded.  Never 500.

    `+` in a query value means a space (form encoding): write `1e%2B3` or
    `1e3`, not `1e+3` (the problem says so when it sees the space).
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
  - name: free rod
    description: Free rods of finite length — the general adiabatic solver (Secs. adiabatic_approximation, term-rel, simulation) in reduced units, and scenes in SI units.
  - name: amplification
    description: The amplification factor A(q, τ).
  - name: service
    description: Health, metrics, this document and the dashboard.

paths:
  /v1/alpha:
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
  /v1/alpha/curve:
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
  /v1/exponents:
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
  /v1/profile:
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
          explode: true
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
  /v1/bulk:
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
        - $ref: '#/components/parameters/n_max'
        - $ref: '#/components/parameters/spectrumBeta'
        - $ref: '#/components/parameters/n0'
        - $ref: '#/components/parameters/w'
        - name: tau
          in: query
          description: Comma-separated list of τ > 0.
          style: form
          explode: true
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
  /v1/modes:
    get:
      tags: [confined]
      operationId: getModes
      summary: Mode spectrum ε_n(τ)/ε⁰_n of the confined rod at one τ
      parameters:
        - $ref: '#/components/parameters/spectrum'
        - $ref: '#/components/parameters/n_max'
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
  /v1/tension:
    get:
      tags: [free rod]
      operationId: getTension
      summary: Whole-rod tension profile of a free rod of length L (adiabatic solver), reduced units
      description: |
        Solves Eq. classical-mech-ode-for-Phi, Φ'' = ζ̂ I(Φ, τ) with
        I = ∫ ε⁰(q) [exp(2q²(Φ − q²τ)) − 1] dq, on 0 ≤ s ≤ L with
        Φ(0) = Φ(L) = 0, by the energy integral (the symmetric solution has
        its turning point at s = L/2), and differentiates it analytically in
        τ for the coarse-grained tension φ = ∂Φ/∂τ (φ > 0 compressive).
        Spectra: `power` ε⁰ = Λ^{1−β} q^−β (optional cutoffs `qmin`,
        `qmax`; β ≤ 1 needs `qmax`, β ≥ 3 needs `qmin`, β < 5), `thermal`
        (β = 2, Λ = π lp in 3D, 2π lp with `dims=2`: equipartition,
        docs/THERMAL-AND-FRICTION.md; the paper's π lp/2 is a misprint) and
        `table` (points q, ε⁰ with log-log interpolation, zero outside
        [q₁, qₙ]).  `modes=free` sums over the free rod's bending
        eigenmodes k_n (cos k_nL cosh k_nL = 1, k_nL = 4.730, 7.853, …)
        instead of integrating; `modes=hinged` (older name `discrete`) over
        q_n = nπ/L (`power` and `thermal`, at most 2·10⁵ modes).
        `zeta_hat` = ζ∥/ζ⊥ enters Φ'' = ζ̂I, λ ∝ ζ̂^{−1/2}, δR∥ and δR_G∥.
        The grid is `s=a,b,c` or `n` points uniform on [0, L], not both.

        Also returned: the bulk values (L → ∞), the boundary-layer width λ
        (`lambda_def`: Eq. lambda-beta for a power law with 1 < β < 3,
        Eq. b-of-t for β ≤ 1, otherwise λ² = 2Φ_b/(ζ̂|I(0, τ)|)), the
        crossover time τ_f of λ(τ_f) = L (Eq. tension-rel-time; `null`, with
        `tau_f_detail` saying why, when there is no root or the bulk
        solution ends before it), δR∥ = 2Φ'(0)/ζ̂ = −∫₀ᴸ I ds (Eqs.
        del-r-exact, del-r-exact2, rparsum, signs as in docs/PAPER-ERRATA.md)
        and δR_G∥ = 2√3/(ζ̂L²) ∫₀ᴸ Φ ds (Eq. dtrg2 with its factor 1/ζ̂);
        the local stored-length release Δε_l(s) = Φ''/ζ̂ (Eq.
        coarse-graining) on the grid; the mode spectrum ε(k, τ) at L/2 on
        `nk` wave numbers; w² over the free rod's modes (Eq. golubo1), the
        bending energy and the dissipation rate (reduced units; `null`
        with `energetics_detail` when they cannot meet tol).
        `errors` holds the absolute error estimate of every scalar;
        `accuracy.error_estimate` is the largest relative one (profile
        points relative to the mid-rod values).
      parameters:
        - name: spectrum
          in: query
          required: true
          description: Kind of initial spectrum ε⁰(q).
          schema: {type: string, enum: [power, thermal, table]}
          example: thermal
        - name: beta
          in: query
          description: Exponent β of `spectrum=power` (required there, refused otherwise); the solver takes β < 5 (else a 422).
          schema: {type: number}
        - name: Lambda
          in: query
          description: Length Λ of `spectrum=power` (refused otherwise).
          schema: {type: number, exclusiveMinimum: 0, default: 1}
        - name: lp
          in: query
          description: Persistence length κ/(k_BT) of `spectrum=thermal` (required there, refused otherwise); Λ = π lp (3D) or 2π lp (dims=2).
          schema: {type: number, exclusiveMinimum: 0}
          example: 1
        - name: dims
          in: query
          description: 'Transverse components of a thermal contour: 3 (two components, a rod in space) or 2 (one, a rod in a plane); `spectrum=thermal` only.'
          schema: {type: integer, enum: [2, 3], default: 3}
        - name: q
          in: query
          description: Wave numbers of `spectrum=table`, increasing, > 0 (with `eps`, the same length, at least 2).
          style: form
          explode: true
          schema: {type: array, minItems: 2, maxItems: 10000, items: {type: number, exclusiveMinimum: 0}}
        - name: eps
          in: query
          description: Stored length ε⁰ > 0 at each `q` of `spectrum=table`.
          style: form
          explode: true
          schema: {type: array, minItems: 2, maxItems: 10000, items: {type: number, exclusiveMinimum: 0}}
        - name: qmin
          in: query
          description: Lower cutoff of `power` or `thermal` (0 = none; e.g. π/L); refused for `table`.
          schema: {type: number, minimum: 0, default: 0}
        - name: qmax
          in: query
          description: Upper cutoff q_N of `power` or `thermal` (0 = none; else > qmin); refused for `table`.
          schema: {type: number, minimum: 0, default: 0}
        - name: modes
          in: query
          description: 'The integral over q (the paper''s equation), or the sum over the free rod''s eigenmodes (`free`) or over the hinged q_n = nπ/L (`hinged`; `discrete` is its older name); not for `table`.'
          schema: {type: string, enum: [continuum, free, hinged, discrete], default: continuum}
        - name: zeta_hat
          in: query
          description: 'Friction anisotropy ζ̂ = ζ∥/ζ⊥ in (0, 1]; 1/2 is the free-draining convention, slender-body theory gives 0.54–0.72 (docs/THERMAL-AND-FRICTION.md).'
          schema: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.5}
        - name: nk
          in: query
          description: Wave numbers of the mode spectrum at L/2, logarithmic from the lowest free mode (or qmin) to 4τ^{−1/4} (or qmax).
          schema: {type: integer, minimum: 2, maximum: 1000, default: 41}
        - name: L
          in: query
          required: true
          description: Rod length, > 0 (reduced units).
          schema: {type: number, exclusiveMinimum: 0}
          example: 10
        - name: tau
          in: query
          required: true
          description: Time τ = κt/ζ⊥, > 0; outside [1e-300, 1e300] a 422.
          schema: {type: number, exclusiveMinimum: 0}
          example: 1
        - name: s
          in: query
          description: Arc lengths in [0, L], any order (1 to 10000 values); instead of `n`.
          style: form
          explode: true
          schema: {type: array, minItems: 1, maxItems: 10000, items: {type: number, minimum: 0}}
        - name: n
          in: query
          description: Points of the uniform grid on [0, L] (without `s`).
          schema: {type: integer, default: 201, minimum: 2, maximum: 100000}
          example: 5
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
  /v1/amplification:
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
  /v1/scene:
    post:
      tags: [free rod]
      operationId: postScene
      summary: A rod in physical units (SI), computed only as far as the requested observables need
      description: |
        The one endpoint with a JSON request body: a rod (length, and
        persistence length or bending stiffness), a solvent (viscosity,
        temperature), an initial spectrum (thermal, power law or a table),
        a list of times and the observables wanted (`tension_mid`,
        `tension_profile`, `lambda`, `delta_R`, `delta_RG`).  Unknown
        members are a 400 naming them.

        Every time is classified — `regime` (`bulk power law`,
        `boundary layers`, `overlapping layers`, or `terminal relaxation`
        after τ_f), `type` (I, II, ground; a table by its local exponent
        `beta_eff` at q ~ τ^{−1/4}), `modes` (continuum or discrete) — and
        each effect is included or skipped by its estimated relative size
        `size` (skipped when 10 × size < tol): `free ends` (the boundary
        layers), `end interaction` (the two layers overlapping on the
        finite rod), `discreteness` (the modes q_n = nπ/L), `upper cutoff`,
        `lower cutoff`.  An effect the method cannot include (the
        discreteness of a table spectrum) is listed as skipped with
        `EXCEEDS` in its criterion.  The cheapest method valid there is
        used (`method`): the similarity solutions (√(α_β/τ) and the type II
        boundary layer χ_β(s/λ_β)), the bulk root of the continuum
        constraint, or the general adiabatic solver of `/tension`.  The
        response lists, per time, the effects included and skipped, each
        with the number that decided it (e.g. "lambda/L = 0.000679: ends
        independent ..."), and `checks` of the theory's assumptions
        (weakly bending, Eq. wbLambda; length-scale separation Qλ > 3,
        Eq. selfconsistency2), reported, not enforced.  A time that cannot
        be solved carries `error` instead of values; the request fails
        (422) only if no time can be solved.

        `buckle scene FILE.json` prints the same body.  The result is a
        pure function of the request body and is cached by its SHA-256.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/SceneRequest'}
            examples:
              actin:
                summary: An actin filament in water at 20 °C (lp ≈ 17 µm, L = 10 µm); docs/scene-actin.json
                value:
                  rod: {"L": 1.0e-05, "lp": 1.7e-05, "d": 7.0e-09}
                  solvent: {"eta": 0.001, "T": 293.15}
                  initial: {"spectrum": "thermal"}
                  times: [1.0e-06, 1.0e-05, 0.0001, 0.001, 0.01, 0.1, 1, 10]
                  observables: ["tension_mid", "lambda", "delta_R", "delta_RG"]
                  tol: 1.0e-06
              microtubule:
                summary: A microtubule in water at 20 °C (lp ≈ 5 mm, L = 20 µm); docs/scene-microtubule.json
                value:
                  rod: {"L": 2.0e-05, "lp": 0.005, "d": 2.5e-08}
                  solvent: {"eta": 0.001, "T": 293.15}
                  initial: {"spectrum": "thermal"}
                  times: [1.0e-06, 0.0001, 0.01, 1]
                  observables: ["tension_mid", "tension_profile", "lambda", "delta_R", "delta_RG"]
                  n: 5
                  tol: 1.0e-06
      responses:
        '200':
          $ref: '#/components/responses/Scene'
        '412':
          $ref: '#/components/responses/PreconditionFailed'
        '400':
          $ref: '#/components/responses/SceneBadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/BodyTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/Unprocessable'
        '503':
          $ref: '#/components/responses/Overloaded'
  /v1/simulate:
    post:
      tags: [free rod]
      operationId: postSimulate
      summary: Simulate the rod's equations of motion, with the theory's prediction side by side
      description: |
        A direct simulation (libbuckle `buckle/sim.h`, docs/SIMULATION.md) of
        the equations the theory starts from — Eq. perp-eq-motion with the
        tension as the Lagrange multiplier of the local constraint — in
        reduced units (κ = ζ⊥ = 1, τ = κt/ζ⊥): a rod with free or hinged
        ends on a uniform grid of `M` intervals, an initial state (the
        confined rod's N-mode spectra, any spectrum ε⁰(q) the adiabatic
        solver takes as Gaussian random modes, or an explicit contour),
        the times, the observables, an ensemble of `realisations` seeded by
        `seed` (bit-for-bit reproducible), and optional `effects`.

        Every scalar at every time carries the ensemble mean with its
        standard error and the theory's prediction for the same rod,
        spectrum and time — the adiabatic solver (as `/tension`) for a
        free rod with ε⁰(q), the confined-rod solver (as `/bulk`) for hinged
        ends with mode spectra, the bulk root over the hinged modes for
        hinged ends with ε⁰(q) — with `z`, the difference in standard
        errors, and `rel`, the relative difference; `theory.dropped` is the
        relative size of what the leading-order theory leaves out (the
        stored length per length).  Where there is no prediction (`w2`; an
        explicit contour; a free rod with mode spectra), `theory` is null
        and `why` says why.

        Before it starts, the request's cost is estimated; a request whose
        estimate exceeds the compute deadline (`--deadline`) gets a 422
        `/problems/cost-exceeds-deadline` that says how many realisations,
        or how fine a grid, would fit.  A simulation that runs past the
        deadline, or whose client disconnects, is stopped (422
        `/problems/deadline-exceeded`).  `thermal_noise` (or `noise`
        alone) adds the solvent's random force at the persistence length
        `noise.lp` (κ/k_BT in the rod's length unit, ≥ `rod.L`; without it,
        the lp of a thermal initial spectrum; docs/SIMULATION.md "Thermal
        noise"): steps on a fixed schedule that resolves the grid's bending
        time (O(M⁴) per unit time, so the cost estimate refuses large grids),
        and the tension at a time is the last step's, a white noise in time
        (its integral `Phi_mid` is the quantity to average);
        `longitudinal_bending` adds the terms the header sim.h names (O(ε)).

        `buckle simulate FILE.json` prints the same body (with a progress
        bar on stderr when stderr is a terminal; no deadline).  The result
        is a pure function of the request body and is cached by its SHA-256.
      requestBody:
        required: true
        content:
          application/json:
            schema: {$ref: '#/components/schemas/SimulateRequest'}
            examples:
              hinged:
                summary: A hinged rod, eight flat modes, against the confined-rod solver; docs/simulate-hinged.json
                value:
                  rod: {"L": 1, "M": 128, "ends": "hinged"}
                  initial: {"modes": "flat", "n_max": 8, "eps0": 1.0e-08}
                  times: [0.0001, 0.01]
                  observables: ["tension_mean", "Phi_mid"]
                  tol: 1.0e-07
              free:
                summary: A free rod with a β = 2 spectrum, 16 realisations, against the adiabatic solver; docs/simulate-free.json
                value:
                  rod: {"L": 100, "M": 200}
                  initial: {"spectrum": "power", "beta": 2, "Lambda": 2000, "qmin": 0.05}
                  times: [1, 10]
                  observables: ["tension_mid", "width", "delta_R", "delta_RG", "w2"]
                  realisations: 16
                  seed: 7
                  tol: 0.0001
              noise:
                summary: A free rod heated from straight by the solvent's noise at lp = 10 (two components, 32 realisations)
                value:
                  rod: {"L": 1, "M": 16}
                  initial: {"modes": "flat", "n_max": 4, "eps0": 1.0e-06}
                  times: [0.0001, 0.001]
                  observables: ["stored", "Phi_mid", "mode_spectrum"]
                  effects: ["two_components", "thermal_noise"]
                  noise: {"lp": 10}
                  realisations: 32
                  tol: 1.0e-05
              modes:
                summary: The mode spectrum of a hinged rod with the theory beside it
                value:
                  rod: {"L": 1, "M": 16, "ends": "hinged"}
                  initial: {"modes": "flat", "n_max": 2, "eps0": 1.0e-08}
                  times: [0.001]
                  observables: ["mode_spectrum"]
                  tol: 1.0e-07
      responses:
        '200':
          $ref: '#/components/responses/Simulate'
        '412':
          $ref: '#/components/responses/PreconditionFailed'
        '400':
          $ref: '#/components/responses/SceneBadRequest'
        '404':
          $ref: '#/components/responses/NotFound'
        '405':
          $ref: '#/components/responses/MethodNotAllowed'
        '413':
          $ref: '#/components/responses/BodyTooLarge'
        '414':
          $ref: '#/components/responses/UriTooLong'
        '415':
          $ref: '#/components/responses/UnsupportedMediaType'
        '422':
          $ref: '#/components/responses/SimulateUnprocessable'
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
  /cache-key/{endpoint}:
    get:
      tags: [service]
      operationId: getCacheKey
      summary: The cache key of a request (for a cache in front)
      description: |
        The key this daemon's cache uses for `GET /{endpoint}?{query}` —
        the normalised query: keys sorted, numbers in round-trip form,
        defaults filled in — in the `Buckle-Cache-Key` header of an empty
        200, so that an HTTP cache in front keys on it too
        (deploy/nginx/buckle.conf asks for it with auth_request): `beta=2`
        and `beta=2.0` are one entry.  Nothing is computed.  Without the
        header when the request is not a valid one (its answer is a
        no-store problem, nothing to key).  The query string is the one of
        the request to key; endpoint is its path without the leading slash,
        `v1/alpha` or `v1/alpha/curve`; an old path without `v1/` has no key
        (it is a 308).
      parameters:
        - name: endpoint
          in: path
          required: true
          description: 'The API path whose cache key is asked, without the leading slash (`v1/alpha`).'
          schema: {type: string}
          example: v1/alpha
      responses:
        '200':
          description: The key in Buckle-Cache-Key, or no such header.
          headers:
            Buckle-Cache-Key:
              description: >-
                The software version, a space and the normalised request,
                e.g. `0.1.0 alpha?beta=2&tol=1e-10`: after an upgrade every
                key is new.  The answer itself may be cached for 60 s
                (Cache-Control: public, max-age=60).
              schema: {type: string}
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
      description: |
        The lab dashboard (docs/SERVER.md): one HTML page with its chart
        library (uPlot, from npm) inlined, that loads nothing but this
        daemon's API — /tension, POST /scene, /profile, /alpha/curve,
        /alpha, /bulk, /modes, /amplification — and keeps its state in the
        URL fragment.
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

  /favicon.ico:
    get:
      tags: [service]
      operationId: getFavicon
      summary: The dashboard's icon (SVG; also at /favicon.svg)
      responses:
        '200':
          description: The icon.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            image/svg+xml:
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
  /favicon.svg:
    get:
      tags: [service]
      operationId: getFaviconSvg
      summary: The dashboard's icon
      responses:
        '200':
          description: The icon.
          headers:
            ETag: {$ref: '#/components/headers/ETag'}
          content:
            image/svg+xml:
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
    n_max:
      name: n_max
      in: query
      required: true
      description: 'The highest mode number N: modes n = 1 … floor(N); 1 ≤ N ≤ 1e300 (written e.g. `1e20`); 1. (Called N in the paper; `n_max` so that it does not clash with the grid size `n`.)' 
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
          schema: {$ref: '#/components/schemas/AlphaCurveCsv'}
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
          schema: {$ref: '#/components/schemas/ProfileCsv'}
    Bulk:
      description: Time-integrated tension, tension and observables on the τ grid.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Bulk'}
        text/csv:
          schema: {$ref: '#/components/schemas/BulkCsv'}
    Modes:
      description: The normalised mode spectrum at τ.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Modes'}
        text/csv:
          schema: {$ref: '#/components/schemas/ModesCsv'}
    Tension:
      description: The tension profile and the rod's observables.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Tension'}
          examples:
            thermal:
              summary: A thermal spectrum (lp = 1) on a rod of length 10 at τ = 1, 5 points
              description: 'The body of `buckle tension spectrum=thermal lp=1 L=10 tau=1 n=5` (version 0.1.0).'
              value:
                meta: {"software": "buckle", "version": "0.1.0", "api": "v1", "request": "GET /v1/tension?L=10&dims=3&format=json&lp=1&modes=continuum&n=5&nk=41&qmax=0&qmin=0&spectrum=thermal&tau=1&tol=1e-10&zeta_hat=0.5"}
                spectrum: {"kind": "thermal", "beta": 2.0, "Lambda": 3.141592653589793, "lp": 1.0, "dims": 3, "qmin": null, "qmax": null, "modes": "continuum"}
                L: 10.0
                tau: 1.0
                zeta_hat: 0.5
                s: [0.0, 2.5, 5.0, 7.5, 10.0]
                Phi: {"value": [0.0, 0.5830333844687049, 0.6894460618155522, 0.5830333844687049, 0.0], "error": [6.12351113651812e-16, 1.2696398951814085e-14, 1.2243149094866094e-14, 1.2696398951814085e-14, 6.12351113651812e-16]}
                tension: {"value": [0.0, 0.2537662857026206, 0.31536226665680733, 0.2537662857026206, 0.0], "error": [2.8009795963229263e-16, 2.0119700426082862e-13, 9.595434737509306e-14, 2.0119700426082862e-13, 2.8009795963229263e-16]}
                release: {"value": [-0.46386480428950005, -0.13143102929778325, -0.05665863919603404, -0.13143102929778325, -0.46386480428950005], "error": [4.742114885568179e-15, 1.622558194033165e-14, 1.7279872749245567e-14, 1.622558194033165e-14, 4.742114885568179e-15]}
                Phi_bulk: {"value": 0.7649508673897594, "error": 1.189434850418164e-14}
                tension_bulk: {"value": 0.3824754336948797, "error": 1.8884786997750548e-14}
                Phi_mid: {"value": 0.6894460618155522, "error": 1.2243149094866094e-14}
                tension_mid: {"value": 0.31536226665680733, "error": 9.595434737509306e-14}
                alpha_bulk: 0.1462874573800863
                Q_bulk: 0.6184459828431903
                lambda: {"value": 2.5066282746310002, "error": 4.452666279474827e-15}
                lambda_def: "lambda-beta"
                lambda_over_L: 0.25066282746310004
                tau_f: {"value": 64162.389091777244, "error": 1.3755875382227166e-09}
                delta_R: {"value": 1.738831034707713, "error": 1.9988480802608745e-14}
                delta_RG: {"value": 0.3519641817874608, "error": 6.2337914758894024e-15}
                Phi_prime_0: {"value": 0.4347077586769283, "error": 4.224924100386072e-15}
                w2: {"value": 5.052856091463398, "error": 5.108112334848694e-14}
                bending_energy: {"value": 3.2647537804583227, "error": 6.119748776168966e-14}
                dissipation: {"value": 0.8864409560369595, "error": 5.494220924017802e-13}
                ends_independent: false
                mid_deficit: 0.09870543167282383
                regime: "II"
                mode_spectrum: {"k": [0.47300407448627035, 0.4989359064572771, 0.5262894173220712, 0.5551425487732913, 0.5855775155553021, 0.6176810397286874, 0.651544597777987, 0.6872646812667951, 0.7249430717829329, 0.7646871309571339, 0.8066101063816242, 0.8508314543002907, 0.8974771799899177, 0.9466801968023808, 0.9985807048908615, 1.0533265906992322, 1.1110738483529266, 1.1719870241520163, 1.23623968543304, 1.3040149151355707, 1.3755058334827523, 1.4509161482622919, 1.530460735275887, 1.6143662506110403, 1.7028717764798766, 1.7962295024652326, 1.8947054441151716, 1.9985802009335145, 2.108149755926202, 2.2237263189817584, 2.345639216488975, 2.474235829726735, 2.609882584699838, 2.7529659962412705, 2.9038937693560363, 3.0630959609447266, 3.2310262052170597, 3.4081630062871335, 3.5950111016335176, 3.7921029003092825, 4.0], "eps": {"value": [1.752359836273414, 1.5922425137017593, 1.4442179327391995, 1.3064694807098174, 1.1773249060533866, 1.0552679411003176, 0.9389668302602165, 0.8273240300032791, 0.7195502017840711, 0.6152618206028786, 0.5145935257260698, 0.41830212189375066, 0.32781900545218595, 0.2451867177653737, 0.1728072829506343, 0.11295940334736039, 0.06713371019775809, 0.035385689002719926, 0.016036864217765068, 0.0060121338208403916, 0.001776805938865714, 0.00038986401918473027, 5.8944897354707654e-05, 5.596844660412916e-06, 2.9738222715036107e-07, 7.66170166202898e-09, 8.01077078527591e-11, 2.725121370022675e-13, 2.292610415048594e-16, 3.3937452267328555e-20, 5.794774947868188e-25, 6.75973598704994e-31, 2.8136593981518655e-38, 1.8677049002507288e-47, 7.285436504903479e-59, 4.844851845587913e-73, 1.1849820870167116e-90, 1.5934633899924534e-112, 1.117930695092396e-139, 2.2118415821175977e-173, 3.322609152971749e-215], "error": [1.3361607869005963e-14, 1.3154296355725154e-14, 1.2946640683533257e-14, 1.2725095599470582e-14, 1.2473645415027124e-14, 1.2173550893432947e-14, 1.1803386383082368e-14, 1.1339606812022753e-14, 1.0757974119637198e-14, 1.0036236121074533e-14, 9.15841357469137e-15, 8.194949356264649e-15, 7.1566885831231e-15, 5.9774967942531684e-15, 4.714757856822432e-15, 3.4565073382217568e-15, 2.309046776586706e-15, 1.3711224317517611e-15, 7.016615888551071e-16, 2.9773252338230217e-16, 9.983563282321969e-17, 2.4916994713739676e-17, 4.296214255734404e-18, 4.66435736405303e-19, 2.8415454857136705e-20, 8.4171867479830635e-22, 1.014741915791099e-23, 3.991785103547973e-26, 3.8948510809254164e-29, 6.706754405092032e-33, 1.3361159511822347e-37, 1.8239638190715282e-43, 8.911234799301017e-51, 6.96378874638451e-60, 3.2072938674496605e-71, 2.5255853299843363e-85, 7.335268912574611e-103, 1.1745184550057913e-124, 9.837813337988485e-152, 2.329772929964214e-185, 4.1993173174218483e-227]}, "eps0": [1.4227230369126351, 1.2786762780626693, 1.1492138537576804, 1.0328591406024747, 0.9282850192223877, 0.8342987373961419, 0.7498283057544893, 0.6739102708766102, 0.6056787263265663, 0.5443554362918137, 0.4892409591759068, 0.4397066699028038, 0.3951875899407211, 0.35517594326617175, 0.31921536476876095, 0.28689569503892204, 0.2578483021689472, 0.2317418772086798, 0.2082786553196488, 0.18719101952685957, 0.16823844833128923, 0.1512047723681454, 0.1358957088208629, 0.12213664546883952, 0.10977064909418884, 0.09865667553178153, 0.0886679609467526, 0.07969057599069566, 0.07162212634553013, 0.06437058483369477, 0.057853241773943694, 0.051995761610703954, 0.04673133505709263, 0.041999917081100895, 0.03774754204356123, 0.033925708176495144, 0.030490824381319764, 0.027403713037200596, 0.024629163148678846, 0.022135528735860895, 0.019894367886486915]}
                accuracy: {"tol": 1.0e-10, "error_estimate": 6.379869297419182e-13}
        text/csv:
          schema: {$ref: '#/components/schemas/TensionCsv'}
          example: |
              # buckle 0.1.0, API v1: GET /v1/tension?L=10&dims=3&format=csv&lp=1&modes=continuum&n=5&nk=41&qmax=0&qmin=0&spectrum=thermal&tau=1&tol=1e-10&zeta_hat=0.5
              # s: arc length s along the rod, 0..L [reduced length]
              # Phi: time-integrated tension Phi(s, tau) = int_0^tau phi dtau [L^2]
              # Phi_err: error estimate of time-integrated tension Phi(s, tau) = int_0^tau phi dtau [L^2]
              # tension: tension phi(s, tau) = f/kappa [1/L^2]
              # tension_err: error estimate of tension phi(s, tau) = f/kappa [1/L^2]
              # release: released stored length Delta eps(s) = Phi''/zeta_hat [1]
              # release_err: error estimate of released stored length Delta eps(s) = Phi''/zeta_hat [1]
              s,Phi,Phi_err,tension,tension_err,release,release_err
              0,0,6.12351113651812e-16,0,2.8009795963229263e-16,-0.46386480428950005,4.742114885568179e-15
              2.5,0.5830333844687049,1.2696398951814085e-14,0.2537662857026206,2.0119700426082862e-13,-0.13143102929778325,1.622558194033165e-14
              5,0.6894460618155522,1.2243149094866094e-14,0.31536226665680733,9.595434737509306e-14,-0.05665863919603404,1.7279872749245567e-14
              7.5,0.5830333844687049,1.2696398951814085e-14,0.2537662857026206,2.0119700426082862e-13,-0.13143102929778325,1.622558194033165e-14
              10,0,6.12351113651812e-16,0,2.8009795963229263e-16,-0.46386480428950005,4.742114885568179e-15
    Scene:
      description: The classified and solved times.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Scene'}
          examples:
            actin:
              summary: The actin filament of the request example
              description: 'The body of `buckle scene docs/scene-actin.json` (version 0.1.0).  With its 7 nm diameter the slender-body friction is 8.1 times below 4πη, so t_f = 0.030 s; λ/L = 0.28 already at 1 µs (overlapping layers), terminal relaxation from 0.1 s on.  The stored length L/(π² lp) = 0.060 is small (weakly bending holds); the quench check fails because the rod relaxes from the solvent''s own temperature (the theory leaves that noise out).'
              value:
                meta: {"software": "buckle", "version": "0.1.0", "api": "v1", "request": "POST /v1/scene"}
                units: {"L": 1.0e-05, "kappa": 6.880533323949999e-26, "lp": 1.7e-05, "T": 293.15, "eta": 0.001, "zeta_perp": 0.0015507222587339375, "zeta_par": 0.0008902071270504251, "zeta_hat": 0.5740596822136419, "tau_per_second": 4.436986239926356e-23, "friction": "slender body", "d": 7.0e-09, "viscous_time": 4.89118e-11, "rho": 998.2}
                spectrum: {"kind": "thermal", "beta": 2.0, "Lambda": 5.340707511102648e-05, "lp": 1.7e-05, "dims": 3, "qmin": null, "qmax": 448798950.5128276}
                tol: 1.0e-06
                tau_f: {"value": 1.3348516685609684e-24, "error": 1.3272218676265607e-37}
                t_f: {"value": 0.0300846474697006, "error": 2.991268838482108e-15}
                lambda_def: "lambda-beta"
                stored_length: 0.05955897577281653
                observables: ["tension_mid", "lambda", "delta_R", "delta_RG"]
                times: [{"t": 1.0e-06, "tau": 4.436986239926356e-29, "stage": "overlapping layers", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "continuum", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 0.2755541043287642, "tau_over_tau_f": 3.323954522010398e-05, "live_modes": 33.35800411282351, "alpha_bulk": 0.14199498133215674, "alpha_c": 0.0, "lambda": {"value": 2.7555410432876423e-06, "error": 3.244533831067379e-19}, "tension_mid": {"value": 3.1293674133053243e-12, "error": 6.323376600508428e-25}, "tension_bulk": {"value": 4.0490269408772734e-12, "error": 1.070697093935059e-25}, "delta_R": {"value": 9.087695814449082e-09, "error": 6.430297441895616e-23}, "delta_RG": {"value": 1.9428755969422984e-09, "error": 2.1831852028944573e-23}, "effects": {"included": [{"effect": "free ends", "size": 0.3711307319296238, "criterion": "lambda/L = 0.276: the boundary layers hold a share 2 ell D/(L psi_b) = 0.37 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 1.0013789755547524, "criterion": "lambda/L = 0.276: the two boundary layers overlap (influence of the far end at L/2 ~ 1.0e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 0.021331071794660126, "criterion": "pi tau^(1/4)/L = 0.0256, 33.4 live modes: discreteness ~ 2.1e-02 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ..."}, {"effect": "upper cutoff", "size": 0.015067095017651704, "criterion": "qmax tau^(1/4) = 36.6: released length above qmax ~ 1.5e-02 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": true, "value": 20.725409126186825, "criterion": "Q min(lambda, L) = 20.7 >= 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 20444.964200867682, "criterion": "t / (rho d^2/eta) = 2.04e+04 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 18.99353195263503, "criterion": "1/(Q d) = 19 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.000000000000002, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}, {"t": 1.0e-05, "tau": 4.436986239926357e-28, "stage": "overlapping layers", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "continuum", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 0.36745730384297587, "tau_over_tau_f": 0.0003323954522010399, "live_modes": 18.602310263409965, "alpha_bulk": 0.14387030359323988, "alpha_c": 0.0, "lambda": {"value": 3.674573038429759e-06, "error": 4.1763575451436763e-19}, "tension_mid": {"value": 7.804229248396575e-13, "error": 1.9454922593265683e-26}, "tension_bulk": {"value": 1.3169954351176477e-12, "error": 3.4526456535232285e-26}, "delta_R": {"value": 2.1227307063129303e-08, "error": 1.5221018376224596e-22}, "delta_RG": {"value": 5.117426793097081e-09, "error": 4.4443634542838213e-23}, "effects": {"included": [{"effect": "free ends", "size": 0.49417319445588437, "criterion": "lambda/L = 0.367: the boundary layers hold a share 2 ell D/(L psi_b) = 0.49 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 1.6474492924862538, "criterion": "lambda/L = 0.367: the two boundary layers overlap (influence of the far end at L/2 ~ 1.6e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 0.037797200386363854, "criterion": "pi tau^(1/4)/L = 0.0456, 18.6 live modes: discreteness ~ 3.8e-02 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ..."}, {"effect": "upper cutoff", "size": 0.00838575211537442, "criterion": "qmax tau^(1/4) = 65.1: released length above qmax ~ 8.4e-03 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": true, "value": 15.592927286990898, "criterion": "Q min(lambda, L) = 15.6 >= 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 204449.64200867686, "criterion": "t / (rho d^2/eta) = 2.04e+05 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 33.6651993450851, "criterion": "1/(Q d) = 33.7 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.0000000000000009, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}, {"t": 0.0001, "tau": 4.436986239926356e-27, "stage": "overlapping layers", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "continuum", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 0.49001219007955915, "tau_over_tau_f": 0.003323954522010398, "live_modes": 10.2616916912942, "alpha_bulk": 0.1449271543669833, "alpha_c": 0.0, "lambda": {"value": 4.900121900795592e-06, "error": 5.368836882690374e-19}, "tension_mid": {"value": 1.7270300868975804e-13, "error": 3.456535146398327e-27}, "tension_bulk": {"value": 4.362455485777509e-13, "error": 1.1337550472631216e-26}, "delta_R": {"value": 4.742220831552101e-08, "error": 3.5767928768108385e-22}, "delta_RG": {"value": 1.238520657417308e-08, "error": 1.2174534288992038e-22}, "effects": {"included": [{"effect": "free ends", "size": 0.6584384480685871, "criterion": "lambda/L = 0.49: the boundary layers hold a share 2 ell D/(L psi_b) = 0.66 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 2.3193561445970508, "criterion": "lambda/L = 0.49: the two boundary layers overlap (influence of the far end at L/2 ~ 2.3e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 0.0671129312777149, "criterion": "pi tau^(1/4)/L = 0.0811, 10.3 live modes: discreteness ~ 6.7e-02 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ..."}, {"effect": "upper cutoff", "size": 0.004688476574754427, "criterion": "qmax tau^(1/4) = 116: released length above qmax ~ 4.7e-03 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": true, "value": 11.714460839987396, "criterion": "Q min(lambda, L) = 11.7 >= 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 2044496.4200867685, "criterion": "t / (rho d^2/eta) = 2.04e+06 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 59.75669080815532, "criterion": "1/(Q d) = 59.8 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.0000000000000007, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}, {"t": 0.001, "tau": 4.436986239926356e-26, "stage": "overlapping layers", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "continuum", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 0.6534417574923799, "tau_over_tau_f": 0.03323954522010398, "live_modes": 5.557946034471337, "alpha_bulk": 0.14552217669819936, "alpha_c": 0.0, "lambda": {"value": 6.5344175749238e-06, "error": 6.892187466223373e-19}, "tension_mid": {"value": 3.442111335207414e-14, "error": 6.533157925570042e-28}, "tension_bulk": {"value": 1.49557184312029e-13, "error": 3.8313778128387614e-27}, "delta_R": {"value": 9.989729352612126e-08, "error": 7.818544993917784e-22}, "delta_RG": {"value": 2.738945103842499e-08, "error": 2.7713206744182797e-22}, "effects": {"included": [{"effect": "free ends", "size": 0.8776281960643347, "criterion": "lambda/L = 0.653: the boundary layers hold a share 2 ell D/(L psi_b) = 0.88 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 2.9197520571227202, "criterion": "lambda/L = 0.653: the two boundary layers overlap (influence of the far end at L/2 ~ 2.9e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 0.11943434584384169, "criterion": "pi tau^(1/4)/L = 0.144, 5.56 live modes: discreteness ~ 1.2e-01 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ..."}, {"effect": "upper cutoff", "size": 0.0026279933806014114, "criterion": "qmax tau^(1/4) = 206: released length above qmax ~ 2.6e-03 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": false, "value": 8.793609162733821, "criterion": "Q min(lambda, L) = 8.79 < 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 20444964.200867683, "criterion": "t / (rho d^2/eta) = 2.04e+07 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 106.15530070919195, "criterion": "1/(Q d) = 106 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.000000000000001, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}, {"t": 0.01, "tau": 4.436986239926356e-25, "stage": "overlapping layers", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "discrete", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 0.8713785882865585, "tau_over_tau_f": 0.3323954522010398, "live_modes": 2.9085912755597287, "alpha_bulk": 0.1458570056688134, "alpha_c": 0.0, "lambda": {"value": 8.713785882865585e-06, "error": 8.83446731704678e-19}, "tension_mid": {"value": 6.343450810990631e-15, "error": 1.158195577728988e-28}, "tension_bulk": {"value": 5.456538430979908e-14, "error": 1.3562188211072911e-27}, "delta_R": {"value": 1.9823259193374633e-07, "error": 1.5666842233086324e-21}, "delta_RG": {"value": 5.588562485836034e-08, "error": 5.268268580542938e-22}, "effects": {"included": [{"effect": "free ends", "size": 1.1700260438646257, "criterion": "lambda/L = 0.871: the boundary layers hold a share 2 ell D/(L psi_b) = 1.2 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 3.3980207678609133, "criterion": "lambda/L = 0.871: the two boundary layers overlap (influence of the far end at L/2 ~ 3.4e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 0.21353985684721788, "criterion": "pi tau^(1/4)/L = 0.256, 2.91 live modes: discreteness ~ 2.1e-01 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ... (discrete staircase: a few lowest modes carry the tension)"}, {"effect": "upper cutoff", "size": 0.0014751428693134797, "criterion": "qmax tau^(1/4) = 366: released length above qmax ~ 1.5e-03 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": false, "value": 6.598066480503098, "criterion": "Q min(lambda, L) = 6.6 < 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 204449642.00867686, "criterion": "t / (rho d^2/eta) = 2.04e+08 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 188.6653549753513, "criterion": "1/(Q d) = 189 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.0000000000000004, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}, {"t": 0.1, "tau": 4.436986239926356e-24, "stage": "terminal relaxation", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "discrete", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 1.1620020230083477, "tau_over_tau_f": 3.3239545220103985, "live_modes": 1.4174102676005715, "alpha_bulk": 0.1460453641628037, "alpha_c": 0.0, "lambda": {"value": 1.1620020230083476e-05, "error": 1.1305667956743238e-18}, "tension_mid": {"value": 1.0254622370812147e-15, "error": 2.0356442584691092e-29}, "tension_bulk": {"value": 2.2425242058587586e-14, "error": 5.271944523170037e-28}, "delta_R": {"value": 3.682668463707764e-07, "error": 3.1927753110471917e-21}, "delta_RG": {"value": 1.0544927858693291e-07, "error": 1.2216901336717671e-21}, "effects": {"included": [{"effect": "free ends", "size": 1.5600224409355758, "criterion": "lambda/L = 1.16: the boundary layers hold a share 2 ell D/(L psi_b) = 1.6 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 3.747380200233231, "criterion": "lambda/L = 1.16: the two boundary layers overlap (influence of the far end at L/2 ~ 3.7e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 1.0, "criterion": "pi tau^(1/4)/L = 0.456, 1.42 live modes: discreteness ~ 1.0e+00 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ... (discrete staircase: a few lowest modes carry the tension)"}, {"effect": "upper cutoff", "size": 0.0008286862689025602, "criterion": "qmax tau^(1/4) = 651: released length above qmax ~ 8.3e-04 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": false, "value": 4.259414681686122, "criterion": "Q min(lambda, L) = 4.26 < 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 2044496420.0867684, "criterion": "t / (rho d^2/eta) = 2.04e+09 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 335.3914881107368, "criterion": "1/(Q d) = 335 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.000000000000002, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}, {"t": 1.0, "tau": 4.436986239926356e-23, "stage": "terminal relaxation", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "discrete", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 1.5495546018987696, "tau_over_tau_f": 33.239545220103984, "live_modes": 0.5784345211747699, "alpha_bulk": 0.14615130811499824, "alpha_c": 0.0, "lambda": {"value": 1.5495546018987697e-05, "error": 1.444254972191237e-18}, "tension_mid": {"value": 1.7724013749709172e-17, "error": 5.06812345213207e-31}, "tension_bulk": {"value": 1.5394013654962424e-14, "error": 3.676961132413206e-28}, "delta_R": {"value": 5.512891114025082e-07, "error": 6.444132536561016e-21}, "delta_RG": {"value": 1.5912011076905884e-07, "error": 2.3098077076650494e-21}, "effects": {"included": [{"effect": "free ends", "size": 2.080149142820791, "criterion": "lambda/L = 1.55: the boundary layers hold a share 2 ell D/(L psi_b) = 2.1 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 3.986464487294496, "criterion": "lambda/L = 1.55: the two boundary layers overlap (influence of the far end at L/2 ~ 4.0e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 1.0, "criterion": "pi tau^(1/4)/L = 0.811, 0.578 live modes: discreteness ~ 1.0e+00 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ... (discrete staircase: a few lowest modes carry the tension)"}, {"effect": "upper cutoff", "size": 0.00046573687605545535, "criterion": "qmax tau^(1/4) = 1.16e+03: released length above qmax ~ 4.7e-04 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": false, "value": 2.395679167024186, "criterion": "Q min(lambda, L) = 2.4 < 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 20444964200.867683, "criterion": "t / (rho d^2/eta) = 2.04e+10 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 596.311663195678, "criterion": "1/(Q d) = 596 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 0.9999999999999993, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}, {"t": 10.0, "tau": 4.436986239926356e-22, "stage": "terminal relaxation", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "discrete", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 2.066364271939318, "tau_over_tau_f": 332.3954522010398, "live_modes": 0.10651009826195179, "alpha_bulk": 0.14621089178435634, "alpha_c": 0.0, "lambda": {"value": 2.066364271939318e-05, "error": 1.8414262634295923e-18}, "tension_mid": {"value": 7.712818655757285e-35, "error": 1.0432951210284014e-47}, "tension_bulk": {"value": 1.539401360916314e-14, "error": 1.4208833732365003e-27}, "delta_R": {"value": 5.547767397871601e-07, "error": 2.6234050930132218e-20}, "delta_RG": {"value": 1.6015025002812917e-07, "error": 8.089712635443887e-21}, "effects": {"included": [{"effect": "free ends", "size": 2.7737928334211466, "criterion": "lambda/L = 2.07: the boundary layers hold a share 2 ell D/(L psi_b) = 2.8 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 4.142256167960804, "criterion": "lambda/L = 2.07: the two boundary layers overlap (influence of the far end at L/2 ~ 4.1e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 1.5248735590640161, "criterion": "pi tau^(1/4)/L = 1.44, 0.107 live modes: discreteness ~ 1.5e+00 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ... (discrete staircase: a few lowest modes carry the tension)"}, {"effect": "upper cutoff", "size": 0.00026181851368209944, "criterion": "qmax tau^(1/4) = 2.06e+03: released length above qmax ~ 2.6e-04 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.05955897577281653, "criterion": "stored length int_{pi/L} eps0 dq = 0.0596 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": false, "value": 1.3473266836943898, "criterion": "Q min(lambda, L) = 1.35 < 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 204449642008.67685, "criterion": "t / (rho d^2/eta) = 2.04e+11 >= 10: the solvent's inertia has relaxed (viscous time 4.89e-11 s)"}, {"assumption": "continuum", "holds": true, "value": 1060.3007020199916, "criterion": "1/(Q d) = 1.06e+03 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 0.9999999999999996, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5740596822136419, "criterion": "slender body: zeta_perp = 0.001551 Pa s, zeta_hat = 0.5741 (L/d from the diameter)"}]}]
            microtubule:
              summary: The microtubule of the request example
              description: 'The body of `buckle scene docs/scene-microtubule.json` (version 0.1.0).  So stiff a rod stores so little length (4.1e-4) that λ reaches L after t_f = 3.9 ps, far below the viscous time ρd²/η = 0.62 ns: every listed time is terminal relaxation, and from 10 ms on fewer than 3 modes are live.'
              value:
                meta: {"software": "buckle", "version": "0.1.0", "api": "v1", "request": "POST /v1/scene"}
                units: {"L": 2.0e-05, "kappa": 2.02368627175e-23, "lp": 0.005, "T": 293.15, "eta": 0.001, "zeta_perp": 0.0016702063086110194, "zeta_par": 0.0009698014894995057, "zeta_hat": 0.5806477226792504, "tau_per_second": 1.2116385031696728e-20, "friction": "slender body", "d": 2.5e-08, "viscous_time": 6.23875e-10, "rho": 998.2}
                spectrum: {"kind": "thermal", "beta": 2.0, "Lambda": 0.015707963267948967, "lp": 0.005, "dims": 3, "qmin": null, "qmax": 125663706.14359173}
                tol: 1.0e-06
                tau_f: {"value": 4.7798180553787027e-32, "error": 6.208229814231372e-45}
                t_f: {"value": 3.944920900808776e-12, "error": 5.123830084625495e-25}
                lambda_def: "lambda-beta"
                stored_length: 0.0004047781286511394
                observables: ["tension_mid", "tension_profile", "lambda", "delta_R", "delta_RG"]
                times: [{"t": 1.0e-06, "tau": 1.2116385031696727e-26, "stage": "terminal relaxation", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "continuum", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 4.7369108640148445, "tau_over_tau_f": 253490.50719749107, "live_modes": 16.173119461189394, "alpha_bulk": 0.14251482045689162, "alpha_c": 0.0, "lambda": {"value": 9.473821728029689e-05, "error": 1.0210968001269055e-17}, "tension_mid": {"value": 3.731839270163987e-13, "error": 6.710863763445834e-27}, "tension_bulk": {"value": 7.456477373611724e-11, "error": 1.952175445941808e-24}, "tension_profile": {"s": [0.0, 5.0e-06, 1.0e-05, 1.5000000000000002e-05, 2.0e-05], "tension": {"value": [0.0, 2.7988326537022416e-13, 3.731839270163987e-13, 2.7988326537022416e-13, 0.0], "error": [3.3145391055491185e-28, 4.538016894499765e-27, 6.710863763445834e-27, 4.538016894499765e-27, 3.3145391055491185e-28]}}, "delta_R": {"value": 6.022560055698097e-10, "error": 4.8890946216337815e-24}, "delta_RG": {"value": 1.736727897807323e-10, "error": 1.8475627081432224e-24}, "effects": {"included": [{"effect": "free ends", "size": 6.377279588826744, "criterion": "lambda/L = 4.74: the boundary layers hold a share 2 ell D/(L psi_b) = 6.4 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 4.325353221690035, "criterion": "lambda/L = 4.74: the two boundary layers overlap (influence of the far end at L/2 ~ 4.3e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 0.0433237640322326, "criterion": "pi tau^(1/4)/L = 0.0521, 16.2 live modes: discreteness ~ 4.3e-02 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ..."}, {"effect": "upper cutoff", "size": 0.013199333897923366, "criterion": "qmax tau^(1/4) = 41.7: released length above qmax ~ 1.3e-02 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.0004047781286511394, "criterion": "stored length int_{pi/L} eps0 dq = 0.000405 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": true, "value": 37.03835898999728, "criterion": "Q min(lambda, L) = 37 >= 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 1602.8851933480264, "criterion": "t / (rho d^2/eta) = 1.6e+03 >= 10: the solvent's inertia has relaxed (viscous time 6.24e-10 s)"}, {"assumption": "continuum", "holds": true, "value": 21.59922906455038, "criterion": "1/(Q d) = 21.6 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 0.9999999999999991, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5806477226792504, "criterion": "slender body: zeta_perp = 0.00167 Pa s, zeta_hat = 0.5806 (L/d from the diameter)"}]}, {"t": 0.0001, "tau": 1.2116385031696728e-24, "stage": "terminal relaxation", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "continuum", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 8.423551056667277, "tau_over_tau_f": 25349050.719749108, "live_modes": 4.796181723055567, "alpha_bulk": 0.14509220991299487, "alpha_c": 0.0, "lambda": {"value": 0.00016847102113334554, "error": 1.6779789506417194e-17}, "tension_mid": {"value": 1.1736968705956205e-14, "error": 2.078710203949646e-28}, "tension_bulk": {"value": 8.635003523953113e-12, "error": 2.2074772291282557e-25}, "tension_profile": {"s": [0.0, 5.0e-06, 1.0e-05, 1.5000000000000002e-05, 2.0e-05], "tension": {"value": [0.0, 8.802515935287101e-15, 1.1736968705956205e-14, 8.802515935287101e-15, 0.0], "error": [1.0424522317326006e-29, 1.4139506811084094e-28, 2.078710203949646e-28, 1.4139506811084094e-28, 1.0424522317326006e-29]}}, "delta_R": {"value": 1.9310351580768414e-09, "error": 1.5355063414493443e-23}, "delta_RG": {"value": 5.572853200047554e-10, "error": 5.326414999713936e-24}, "effects": {"included": [{"effect": "free ends", "size": 11.317401643565589, "criterion": "lambda/L = 8.42: the boundary layers hold a share 2 ell D/(L psi_b) = 11 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 4.3655769093324235, "criterion": "lambda/L = 8.42: the two boundary layers overlap (influence of the far end at L/2 ~ 4.4e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 0.13675122020709915, "criterion": "pi tau^(1/4)/L = 0.165, 4.8 live modes: discreteness ~ 1.4e-01 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ..."}, {"effect": "upper cutoff", "size": 0.004115395959874734, "criterion": "qmax tau^(1/4) = 132: released length above qmax ~ 4.1e-03 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.0004047781286511394, "criterion": "stored length int_{pi/L} eps0 dq = 0.000405 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": true, "value": 11.765157707374877, "criterion": "Q min(lambda, L) = 11.8 >= 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 160288.51933480267, "criterion": "t / (rho d^2/eta) = 1.6e+05 >= 10: the solvent's inertia has relaxed (viscous time 6.24e-10 s)"}, {"assumption": "continuum", "holds": true, "value": 67.99738855166623, "criterion": "1/(Q d) = 68 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.000000000000001, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5806477226792504, "criterion": "slender body: zeta_perp = 0.00167 Pa s, zeta_hat = 0.5806 (L/d from the diameter)"}]}, {"t": 0.01, "tau": 1.2116385031696729e-22, "stage": "terminal relaxation", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "discrete", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 14.979427403483045, "tau_over_tau_f": 2534905071.9749107, "live_modes": 1.177152572760694, "alpha_bulk": 0.14590926627074094, "alpha_c": 0.0, "lambda": {"value": 0.00029958854806966094, "error": 2.7388392368990495e-17}, "tension_mid": {"value": 3.138365322941498e-16, "error": 6.320162971527241e-30}, "tension_bulk": {"value": 1.2948423346299776e-12, "error": 2.9990241913290207e-26}, "tension_profile": {"s": [0.0, 5.0e-06, 1.0e-05, 1.5000000000000002e-05, 2.0e-05], "tension": {"value": [0.0, 2.3537045747340916e-16, 3.138365322941498e-16, 2.353704574734091e-16, 0.0], "error": [2.787428352971853e-31, 4.203982999198824e-30, 6.320162971527241e-30, 4.2039829991988235e-30, 2.787428352971853e-31]}}, "delta_R": {"value": 5.859983855536002e-09, "error": 5.2168850672957995e-23}, "delta_RG": {"value": 1.691569822054132e-09, "error": 2.0264730515239336e-23}, "effects": {"included": [{"effect": "free ends", "size": 20.11249311637884, "criterion": "lambda/L = 15: the boundary layers hold a share 2 ell D/(L psi_b) = 20 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 4.37905229890937, "criterion": "lambda/L = 15: the two boundary layers overlap (influence of the far end at L/2 ~ 4.4e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 1.0, "criterion": "pi tau^(1/4)/L = 0.521, 1.18 live modes: discreteness ~ 1.0e+00 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ... (discrete staircase: a few lowest modes carry the tension)"}, {"effect": "upper cutoff", "size": 0.0012956317813866884, "criterion": "qmax tau^(1/4) = 417: released length above qmax ~ 1.3e-03 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.0004047781286511394, "criterion": "stored length int_{pi/L} eps0 dq = 0.000405 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": false, "value": 3.725696275103447, "criterion": "Q min(lambda, L) = 3.73 < 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 16028851.933480265, "criterion": "t / (rho d^2/eta) = 1.6e+07 >= 10: the solvent's inertia has relaxed (viscous time 6.24e-10 s)"}, {"assumption": "continuum", "holds": true, "value": 214.72496439012258, "criterion": "1/(Q d) = 215 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.0000000000000016, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5806477226792504, "criterion": "slender body: zeta_perp = 0.00167 Pa s, zeta_hat = 0.5806 (L/d from the diameter)"}]}, {"t": 1.0, "tau": 1.2116385031696728e-20, "stage": "terminal relaxation", "regime": "II", "regime_criterion": "1 < beta = 2 < 3 and q_max tau^(1/4) >= 1: the self-affine type II relaxation (Sec. similarity_solutions)", "beta_eff": 2.0, "modes": "discrete", "method": "general adiabatic solver (energy integral) over the free rod's modes", "lambda_over_L": 26.63760732578669, "tau_over_tau_f": 253490507197.49106, "live_modes": 0.03059702706852041, "alpha_bulk": 0.14616784087180526, "alpha_c": 0.0, "lambda": {"value": 0.0005327521465157338, "error": 4.434607494921494e-17}, "tension_mid": {"value": 7.817770347641134e-49, "error": 1.709920358804863e-61}, "tension_bulk": {"value": 1.1319127653796453e-12, "error": 1.6733011958015323e-25}, "tension_profile": {"s": [0.0, 5.0e-06, 1.0e-05, 1.5000000000000002e-05, 2.0e-05], "tension": {"value": [0.0, 5.863028643467316e-49, 7.817770347641134e-49, 5.863028643467316e-49, 0.0], "error": [6.943574912946401e-64, 3.287755870120821e-61, 1.709920358804863e-61, 3.2892008902886276e-61, 6.943574912946401e-64]}}, "delta_R": {"value": 7.54050382842758e-09, "error": 5.6660623699140955e-22}, "delta_RG": {"value": 2.176755957584028e-09, "error": 1.7017041918393445e-22}, "effects": {"included": [{"effect": "free ends", "size": 35.758321715887305, "criterion": "lambda/L = 26.6: the boundary layers hold a share 2 ell D/(L psi_b) = 36 of int Phi ds; the profile and delta_R are end effects"}, {"effect": "end interaction", "size": 4.383447289910056, "criterion": "lambda/L = 26.6: the two boundary layers overlap (influence of the far end at L/2 ~ 4.4e+00); general solver on the finite rod"}, {"effect": "discreteness", "size": 1.8608769563664649, "criterion": "pi tau^(1/4)/L = 1.65, 0.0306 live modes: discreteness ~ 1.9e+00 (x10 >= tol); summed over the free rod's modes k_n L = 4.730, 7.853, ... (discrete staircase: a few lowest modes carry the tension)"}, {"effect": "upper cutoff", "size": 0.0004091404539520626, "criterion": "qmax tau^(1/4) = 1.32e+03: released length above qmax ~ 4.1e-04 (x10 >= tol)"}], "skipped": []}, "checks": [{"assumption": "weakly bending", "holds": true, "value": 0.0004047781286511394, "criterion": "stored length int_{pi/L} eps0 dq = 0.000405 <= 1/10 (Eq. wbLambda: eps0 << 1)"}, {"assumption": "length-scale separation", "holds": false, "value": 1.178690239300141, "criterion": "Q min(lambda, L) = 1.18 < 10 (Eq. selfconsistency2: the dominant wavelength is short against the tension's variation)"}, {"assumption": "overdamped", "holds": true, "value": 1602885193.3480265, "criterion": "t / (rho d^2/eta) = 1.6e+09 >= 10: the solvent's inertia has relaxed (viscous time 6.24e-10 s)"}, {"assumption": "continuum", "holds": true, "value": 678.7194576880589, "criterion": "1/(Q d) = 679 >= 10: the dominant wavelength is long against the diameter"}, {"assumption": "quench", "holds": false, "value": 1.0000000000000009, "criterion": "eps_thermal(Q)/eps0(Q) = 1 > 1/10: the theory relaxes without noise (a quench to zero temperature); the solvent's own noise at T = 293.1 K is not small: the amplitudes (not the exponents) change"}, {"assumption": "friction", "holds": true, "value": 0.5806477226792504, "criterion": "slender body: zeta_perp = 0.00167 Pa s, zeta_hat = 0.5806 (L/d from the diameter)"}]}]
    Amplification:
      description: A(u) and log A(u).
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Amplification'}
        text/csv:
          schema: {$ref: '#/components/schemas/AmplificationCsv'}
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
    PreconditionFailed:
      description: 'A conditional POST (`If-None-Match`, `If-Match`, …): RFC 9110 §13.1.2 answers a POST whose condition fails with 412, never 304 (`/problems/precondition-failed`); send the body without the condition.'
      headers: *problemHeaders
      content: *problemContent
    NotFound:
      description: No such resource.
      headers: *problemHeaders
      content: *problemContent
    MethodNotAllowed:
      description: Not a method of this resource; `Allow` lists them (GET, HEAD and OPTIONS, the CORS preflight; POST and OPTIONS for /scene).
      headers:
        Allow: {$ref: '#/components/headers/Allow'}
        Cache-Control: {$ref: '#/components/headers/CacheControl'}
      content: *problemContent
    ContentTooLarge:
      description: The request carried a body (GET and HEAD take none).
      headers: *problemHeaders
      content: *problemContent
    BodyTooLarge:
      description: The request body is larger than the daemon accepts (`--max-body-kb`, 1 MiB by default).
      headers: *problemHeaders
      content: *problemContent
    SceneBadRequest:
      description: 'Malformed JSON (`/problems/malformed-body`), or a missing (`/problems/missing-parameter`), unknown (`/problems/unknown-parameter`, with the nearest member suggested) or invalid (`/problems/invalid-parameter`) member: the problem types of a GET, and `param` is the member''s path as sent, e.g. `rod.L`, `rod.Lp`, `initial.Lambda`, `times`.'
      headers: *problemHeaders
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          examples:
            unknown-member:
              summary: An unknown member of rod
              value: {type: /problems/unknown-parameter, title: Unknown parameter, status: 400, detail: 'rod has no member Lp -- did you mean lp? (its members: L, lp, kappa, d)', param: rod.Lp, meta: {software: buckle, version: 0.1.0, api: v1, request: null}}
            malformed:
              summary: A body cut short
              value: {type: /problems/malformed-body, title: Malformed JSON body, status: 400, detail: 'malformed JSON at line 2, column 0: unexpected token near end of file', param: null, meta: {software: buckle, version: 0.1.0, api: v1, request: null}}
    UnsupportedMediaType:
      description: "The body is not declared `Content-Type: application/json` (so that a cross-site form or `text/plain` POST, which a browser sends without a CORS preflight, cannot run a computation; docs/RELIABILITY.md)."
      headers:
        Accept-Post: {schema: {type: string, const: application/json}}
        Cache-Control: {$ref: '#/components/headers/CacheControl'}
      content: *problemContent
    UriTooLong:
      description: The request target is longer than the daemon accepts, or has more query arguments than `--max-args` (64 by default).
      headers: *problemHeaders
      content: *problemContent
    Unprocessable:
      description: Valid, but outside the solvable domain, or stopped at the compute deadline (`/problems/deadline-exceeded`, `--deadline`, 2 s by default; `param` names what to ask less of); `detail` says why and what to ask instead.
      headers: *problemHeaders
      content: *problemContent
    Simulate:
      description: The simulated observables with their standard errors, and the theory's side by side.
      headers: *resultHeaders
      content:
        application/json:
          schema: {$ref: '#/components/schemas/Simulate'}
          examples:
            hinged:
              summary: The hinged rod of the request example
              description: 'The body of `buckle simulate docs/simulate-hinged.json`: one realisation with deterministic amplitudes, so `error` is 0 and `z` null; `rel` is the grid''s O(ds²) error against the confined-rod solver.'
              value:
                meta: {"software": "buckle", "version": "0.1.0", "api": "v1", "request": "POST /v1/simulate"}
                rod: {"L": 1.0, "M": 128, "ds": 0.0078125, "ends": "hinged", "components": 1, "zeta": 0.5}
                realisations: 1
                seed: 1
                tol: 1.0e-07
                integrator: "extrapolation"
                noise: null
                effects: {"simulated": [], "left_out": [{"effect": "thermal_noise", "why": "not asked: the rod relaxes without the solvent's noise (a quench to zero temperature), as the theory does; ask effects thermal_noise with noise.lp"}, {"effect": "longitudinal_bending", "why": "the longitudinal bending terms of Eq. parallel-eq-motion are O(eps Q^2) against the bulk tension (Eq. tension-integral-eq): left out unless asked for"}]}
                cost: {"estimated_seconds": 0.043106675559202765, "estimated_steps": 334.16027565273464}
                stats: {"steps": 405, "rejected": 0, "evals": 3241, "h_min": 3.725290298461914e-12, "h_max": 0.0007933179806859308}
                accuracy: {"tol": 1.0e-07, "error_estimate": 1.0e-06}
                times: [{"tau": 0.0001, "theory": {"solver": "confined", "dropped": 1.0e-08}, "tension_mean": {"value": 97.0940526633428, "error": 0.0, "theory": {"value": 97.09465218955921, "error": 8.805876722852177e-12}, "z": null, "rel": -6.174657438894354e-06}, "Phi_mid": {"value": 0.015510508432746367, "error": 0.0, "theory": {"value": 0.01551437346960139, "error": 4.816716802096731e-17}, "z": null, "rel": -0.0002491261965941494}}, {"tau": 0.01, "theory": {"solver": "confined", "dropped": 1.0e-08}, "tension_mean": {"value": 9.869113287289464, "error": 0.0, "theory": {"value": 9.869608664287023, "error": 1.753200852870943e-14}, "z": null, "rel": -5.019216206127972e-05}, "Phi_mid": {"value": 0.20404217097162192, "error": 0.0, "theory": {"value": 0.20404178134633802, "error": 2.4134904974451205e-16}, "z": null, "rel": 1.9095367690217132e-06}}]
            modes:
              summary: The mode spectrum beside the confined-rod solver's
              description: 'A hinged rod, two flat deterministic modes, M = 16: the simulated ε_n and the confined solver''s own ε_n(τ) (`theory.value`), differing by the grid''s O(ds²) (q̃_n instead of q_n); the modes beyond N are predicted 0 and not compared (below the simulation''s floor), and with one realisation every `z` is null.'
              value:
                meta: {"software": "buckle", "version": "0.1.0", "api": "v1", "request": "POST /v1/simulate"}
                rod: {"L": 1.0, "M": 16, "ds": 0.0625, "ends": "hinged", "components": 1, "zeta": 0.5}
                realisations: 1
                seed: 1
                tol: 1.0e-07
                integrator: extrapolation
                noise: null
                effects: {"simulated": [], "left_out": [{"effect": "thermal_noise", "why": "not asked: the rod relaxes without the solvent's noise (a quench to zero temperature), as the theory does; ask effects thermal_noise with noise.lp"}, {"effect": "longitudinal_bending", "why": "the longitudinal bending terms of Eq. parallel-eq-motion are O(eps Q^2) against the bulk tension (Eq. tension-integral-eq): left out unless asked for"}]}
                cost: {"estimated_seconds": 0.0029149430711348377, "estimated_steps": 171.46723947851987}
                stats: {"steps": 32, "rejected": 0, "evals": 257, "h_min": 1.52587890625e-08, "h_max": 4.402485102346148e-05}
                accuracy: {"tol": 1e-07, "error_estimate": 1e-06}
                s: [0.03125, 0.09375, 0.15625, 0.21875, 0.28125, 0.34375, 0.40625, 0.46875, 0.53125, 0.59375, 0.65625, 0.71875, 0.78125, 0.84375, 0.90625, 0.96875]
                times: [{"tau": 0.001, "theory": {"solver": "confined", "dropped": 1e-08}, "mode_spectrum": {"mean": [7.469389941664018e-09, 2.530611718465696e-09, 1.1640868970781343e-27, 1.9238886308033513e-30, 1.4125866708516484e-29, 5.137096235637256e-31, 1.258411674601063e-36, 3.761581922631319e-37, 7.693686830952288e-38, 1.771809307637583e-38, 1.5749936198414775e-38, 7.761243244363458e-38, 1.6954998402847479e-37, 2.5512654296525013e-37, 1.1642009536529689e-38], "sem": [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], "k": [3.141592653589793, 6.283185307179586, 9.42477796076938, 12.566370614359172, 15.707963267948966, 18.84955592153876, 21.991148575128552, 25.132741228718345, 28.274333882308138, 31.41592653589793, 34.55751918948772, 37.69911184307752, 40.840704496667314, 43.982297150257104, 47.12388980384689], "theory": {"solver": "confined", "value": [7.524411137929221e-09, 2.47558886207078e-09, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], "error": [8.884299327663732e-24, 1.1692009944539074e-23, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]}, "z": [null, null, null, null, null, null, null, null, null, null, null, null, null, null, null], "compared": 2, "why": "predicted below the projection's floor (BK_SIM_THEORY_MODE_FLOOR, or 1e3 tol^2, of the largest mode)"}}]
    SimulateUnprocessable:
      description: 'Valid, but not simulable as asked: the estimated cost exceeds the compute deadline (`/problems/cost-exceeds-deadline`: `detail` says how many realisations or grid points would fit, `param` names which), the run was stopped at the deadline or its client left (`/problems/deadline-exceeded`), an effect that is not simulated, a state that is not weakly bending (`/problems/outside-domain`), or the step limit (`/problems/not-converged`).'
      headers: *problemHeaders
      content:
        application/problem+json:
          schema: {$ref: '#/components/schemas/Problem'}
          examples:
            cost:
              summary: Too many realisations for the deadline
              value: {"type": "/problems/cost-exceeds-deadline", "title": "Estimated cost exceeds the compute deadline", "status": 422, "detail": "the simulation is estimated at 631 s (78.9 steps per realisation, 500 realisation(s), M = 4000) against a compute deadline of 2 s: ask realisations <= 1 (with rod.M = 4000), or run it with the CLI (buckle simulate FILE.json), which has no deadline", "param": "realisations", "meta": {"software": "buckle", "version": "0.1.0", "api": "v1", "request": null}}
    Overloaded:
      description: Too many open connections, every compute worker busy with a full queue (`--workers`, `--queue`), or out of memory; retry after `Retry-After` seconds.
      headers:
        Retry-After: {$ref: '#/components/headers/RetryAfter'}
        Cache-Control: {$ref: '#/components/headers/CacheControl'}
      content: *problemContent

  schemas:
    AlphaCurveCsv:
      type: string
      x-columns: [beta, alpha, sqrt_alpha]
      description: 'CSV (docs/API.md "CSV"): `#` comment lines, then columns beta,alpha,sqrt_alpha.'
    ProfileCsv:
      type: string
      x-columns: [xi, psi, psi_prime, chi, sqrt_alpha_chi]
      description: 'CSV: `#` comment lines, then columns xi,psi,psi_prime,chi and, for type II, sqrt_alpha_chi.'
    BulkCsv:
      type: string
      x-columns: [tau, Phi, tension, tension_over_phi1, Q, alpha, w2, dominant_mode]
      description: 'CSV: `#` comment lines, then columns tau,Phi,tension,tension_over_phi1,Q,alpha,w2,dominant_mode.'
    ModesCsv:
      type: string
      x-columns: [mode_number, q, eps, eps0, log_A]
      description: 'CSV: `#` comment lines, then columns mode_number,q,eps,eps0,log_A.'
    TensionCsv:
      type: string
      x-columns: [s, Phi, Phi_err, tension, tension_err, release, release_err]
      description: 'CSV: `#` comment lines, then columns s,Phi,Phi_err,tension,tension_err,release,release_err.'
    AmplificationCsv:
      type: string
      x-columns: [u, A, log_A]
      description: 'CSV: `#` comment lines, then columns u,A,log_A.'
    Meta:
      type: object
      description: 'Which software made this body, and for which request (every body has it; docs/API.md "Versions").'
      required: [software, version, api, request]
      additionalProperties: false
      properties:
        software: {const: buckle, description: The software.}
        version: {type: string, pattern: '^[0-9]+\.[0-9]+\.[0-9]+', description: 'The version of buckle that computed the body (also the `Buckle-Version` header and `info.version` of this document).'}
        api: {const: v1, description: 'The API version: the path prefix `/v1`.'}
        request:
          type: [string, 'null']
          description: 'The normalised request, `GET /v1/alpha?beta=2&tol=1e-10` (keys sorted, defaults filled in, numbers in shortest form; cut at 4095 bytes), `POST /v1/scene`, or null for a problem.'
    Problem:
      type: object
      description: RFC 9457 problem details.
      required: [meta, type, title, status, detail, param]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        type:
          type: string
          pattern: '^/problems/[a-z0-9-]+$'
          description: 'Problem type, e.g. `/problems/invalid-parameter`, `/problems/outside-domain`.'
        title: {type: string, description: Short summary of the problem type.}
        status:
          description: 'HTTP status code.'
          type: integer
          enum: [308, 400, 404, 405, 412, 413, 414, 415, 422, 431, 503]
        detail: {type: string, description: What went wrong with this request.}
        param:
          type: [string, 'null']
          description: 'The query parameter or JSON member at fault as the request named it (`beta`, `Beta`, `rod.L`, `initial.Lambda`), if one is.' 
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
        tension: {type: number, description: 'Tension (> 0 compressive) with its error estimate.'}
        boundary_layer: {type: number, description: 'λ ∝ τ^δ: (3 − β)/8 (type II), 1/4 (type I).'}
        end_to_end_short: {type: number, description: 'δR∥ ∝ τ^ρ< for τ ≪ τ_f: (β + 1)/8 (type II), 1/4 (type I).'}
        end_to_end_long: {type: number, description: 'δR∥ ∝ τ^ρ> for τ ≫ τ_f: (β − 1)/4 (type II); 0 for type I, whose rod has straightened: δR∥ saturates at ε⁰L (Sec. term-rel).'}
    Regime:
      type: string
      enum: ['I', 'II', 'ground']
    NumberArray:
      type: array
      items: {type: number}
    Alpha:
      type: object
      required: [meta, beta, regime, alpha, sqrt_alpha, psi_inf, exponents, accuracy]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
        regime: {$ref: '#/components/schemas/Regime', description: 'I, II or ground (by β): which similarity class applies.'}
        alpha: {type: number, exclusiveMinimum: 0, description: α_β.}
        sqrt_alpha: {type: number, exclusiveMinimum: 0, description: '√α_β, 1.'}
        psi_inf: {type: number, exclusiveMinimum: 0, description: ψ∞ = 2√α_β.}
        exponents: {$ref: '#/components/schemas/ExponentSet'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
    AlphaCurve:
      type: object
      required: [meta, beta, alpha, sqrt_alpha, accuracy]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        beta: {$ref: '#/components/schemas/NumberArray', description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
        alpha: {$ref: '#/components/schemas/NumberArray', description: 'α_β (or α on a grid), the similarity amplitude, 1.'}
        sqrt_alpha: {$ref: '#/components/schemas/NumberArray', description: '√α_β, 1.'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
    Exponents:
      type: object
      required: [meta, beta, regime, exponents]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
        regime: {$ref: '#/components/schemas/Regime', description: 'I, II or ground (by β): which similarity class applies.'}
        exponents: {$ref: '#/components/schemas/ExponentSet'}
    ProfileII:
      type: object
      required: [meta, type, beta, alpha, sqrt_alpha, psi_inf, delta, psi_prime_0, xi, psi, psi_prime, chi,
                 sqrt_alpha_chi, accuracy]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        type: {const: 'II', description: 'The profile type (the discriminator).'}
        beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
        alpha: {type: number, description: α_β.}
        sqrt_alpha: {type: number, description: '√α_β, 1.'}
        psi_inf: {type: number, description: ψ∞ = 2√α_β.}
        delta: {type: number, description: δ_β = (3−β)/8.}
        psi_prime_0: {type: number, description: ψ'(0).}
        xi: {$ref: '#/components/schemas/NumberArray', description: 'Boundary-layer coordinate ξ = s/λ, 1.'}
        psi: {$ref: '#/components/schemas/NumberArray', description: 'Scaled time-integrated tension ψ(ξ) on xi, 1.'}
        psi_prime: {$ref: '#/components/schemas/NumberArray', description: 'dψ/dξ on xi, 1.'}
        chi: {$ref: '#/components/schemas/NumberArray', description: 'Scaled stored length χ(ξ) on xi, 1.'}
        sqrt_alpha_chi: {$ref: '#/components/schemas/NumberArray', description: '√α_β χ(ξ) on xi (type II), 1.'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
    ProfileI:
      type: object
      required: [meta, type, beta, alpha_inf, alpha_c, psi_prime_0, xi, psi, psi_prime, chi, accuracy]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        type: {const: 'I', description: 'The profile type (the discriminator).'}
        beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
        alpha_inf: {type: number, description: α∞.}
        alpha_c: {type: number, description: 'Existence bound α_c(β) (0 where there is none).'}
        psi_prime_0: {type: number, description: ψ̂'(0).}
        xi: {$ref: '#/components/schemas/NumberArray', description: 'Boundary-layer coordinate ξ = s/λ, 1.'}
        psi: {$ref: '#/components/schemas/NumberArray', description: 'Scaled time-integrated tension ψ(ξ) on xi, 1.'}
        psi_prime: {$ref: '#/components/schemas/NumberArray', description: 'dψ/dξ on xi, 1.'}
        chi: {$ref: '#/components/schemas/NumberArray', description: 'Scaled stored length χ(ξ) on xi, 1.'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
    Profile:
      type: object
      description: A boundary-layer profile, by its `type`.
      discriminator:
        propertyName: type
        mapping: {I: '#/components/schemas/ProfileI', II: '#/components/schemas/ProfileII'}
      oneOf:
        - $ref: '#/components/schemas/ProfileII'
        - $ref: '#/components/schemas/ProfileI'
    ConfinedSpectrum:
      type: object
      description: The spectrum of the confined rod as understood (`/bulk`, `/modes`).
      required: [kind, n_max, mode_count, eps0, normalisation, log_total]
      additionalProperties: false
      properties:
        kind: {type: string, enum: [flat, power, peaked], description: The spectrum asked (`spectrum=`).}
        n_max: {type: number, description: 'The highest mode number N of the spectrum asked (`n_max=`), 1.'}
        mode_count: {type: number, description: 'floor(n_max), the number of modes: a JSON integer up to 2^53, above it the nearest double; 1.'}
        beta: {type: number, description: '`power` only.'}
        n0: {type: number, description: '`peaked` only.'}
        w: {type: number, description: '`peaked` only.'}
        eps0: {type: string, enum: ['1', 'n^-beta', 'exp(-(n-n0)^2/(2 w^2))'], description: 'ε⁰_n before normalisation.'}
        normalisation: {type: string, description: 'How ε⁰_n is normalised (in words).'}
        log_total: {type: number, description: 'ln Σ ε⁰_n of the unnormalised spectrum (flat: ln floor(N)).'}
    ConfinedMethod:
      type: string
      description: 'How the sums over the modes were done: term by term (`direct`), as the continuum limit with Euler–Maclaurin corrections (`continuum`) or both over sub-ranges; `,linear`: the linear residual form for τ ≪ τ_N.'
      enum: [direct, 'direct,linear', continuum, 'continuum,linear', direct+continuum, 'direct+continuum,linear']
    Bulk:
      type: object
      required: [meta, spectrum, tau, Phi, tension, tension_over_phi1, Q, alpha, w2, dominant_mode, method, accuracy]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        spectrum: {$ref: '#/components/schemas/ConfinedSpectrum'}
        tau: {$ref: '#/components/schemas/NumberArray', description: 'Reduced times τ = κt/ζ⊥, in units of l⁴ (l = 1).'}
        Phi: {$ref: '#/components/schemas/NumberArray', description: 'Φ(τ) = ∫₀^τ φ dτ, the time-integrated tension, l².'}
        tension: {$ref: '#/components/schemas/NumberArray', description: 'φ(τ) = f/κ, the tension (> 0 compressive), 1/l².'}
        tension_over_phi1: {$ref: '#/components/schemas/NumberArray', description: 'φ/φ₁ with the Euler force φ₁ = (π/l)², 1.'}
        Q: {$ref: '#/components/schemas/NumberArray', description: 'Q = √(Φ/(2τ)), the wave number of the fastest-growing mode, 1/l.'}
        alpha: {$ref: '#/components/schemas/NumberArray', description: 'α = τQ⁴ (Eq. alpha-def), 1.'}
        w2: {$ref: '#/components/schemas/NumberArray', description: 'w² = 2Σ ε_n/q_n² (Eq. golubo1), the mean squared transverse amplitude, l².'}
        dominant_mode:
          $ref: '#/components/schemas/NumberArray'
          description: 'The mode carrying most stored length: JSON integers up to 2^53, above the nearest double.'
        method:
          type: array
          description: Summation method per point.
          items: {$ref: '#/components/schemas/ConfinedMethod'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
    Modes:
      type: object
      required: [meta, spectrum, tau, Phi, tension_over_phi1, dominant_mode, rel_min, carrying, stride, rows_rule,
                 mode_number, q, eps, eps0, log_A, accuracy]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        spectrum: {$ref: '#/components/schemas/ConfinedSpectrum'}
        tau: {type: number, description: 'The reduced time asked, l⁴.'}
        Phi: {type: number, description: 'Φ(τ), the time-integrated tension, l².'}
        tension_over_phi1: {type: number, description: 'φ/φ₁, the tension over the Euler force, 1.'}
        dominant_mode: {type: number, description: 'The mode number carrying most stored length, 1.'}
        rel_min: {type: number, description: The rel_min asked.}
        carrying: {type: number, description: Modes with ε_n ≥ rel_min · max ε.}
        stride: {type: number, description: 'Stride in n of the rows; 1 if every carrying mode is listed.'}
        rows_rule: {type: string, description: Which modes are listed (the rule in words).}
        mode_number: {$ref: '#/components/schemas/NumberArray', description: 'Mode numbers n (integers up to 2^53, as dominant_mode), 1.'}
        q: {$ref: '#/components/schemas/NumberArray', description: 'Wave numbers q_n = nπ/l, 1/l.'}
        eps: {$ref: '#/components/schemas/NumberArray', description: ε_n(τ) as a fraction of the total stored length.}
        eps0: {$ref: '#/components/schemas/NumberArray', description: ε⁰_n as a fraction of the total stored length.}
        log_A: {$ref: '#/components/schemas/NumberArray', description: 'ln A(q_n, τ).'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
    TensionSpectrum:
      type: object
      description: The spectrum of `/tension` as understood (normalised parameters).
      discriminator: {propertyName: kind}
      oneOf:
        - type: object
          required: [kind, beta, Lambda, qmin, qmax, modes]
          additionalProperties: false
          properties:
            kind: {const: power, description: 'The spectrum''s family.'}
            beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
            Lambda: {type: number, exclusiveMinimum: 0, description: 'Length Λ of ε⁰(q) = (Λq)^−β/… (length); thermal: π lp (dims 3), 2π lp (dims 2).'}
            qmin: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Lower cutoff of ε⁰(q), 1/L (reduced); null: none.'}
            qmax: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Upper cutoff of ε⁰(q), 1/L (reduced); null: none.'}
            modes: {type: string, enum: [continuum, free, hinged], description: 'How the modes are treated (see the enum).'}
        - type: object
          required: [kind, beta, Lambda, lp, dims, qmin, qmax, modes]
          additionalProperties: false
          properties:
            kind: {const: thermal, description: 'The spectrum''s family.'}
            beta: {const: 2, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
            Lambda: {type: number, exclusiveMinimum: 0, description: 'π lp (dims 3), 2π lp (dims 2).'}
            lp: {type: number, exclusiveMinimum: 0, description: 'Persistence length κ/(k_BT) (length).'}
            dims: {type: integer, enum: [2, 3], description: 'Transverse components of the thermal contour: 3 (a rod in space) or 2 (in a plane).'}
            qmin: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Lower cutoff, 1/L (reduced); null: none.'}
            qmax: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Upper cutoff, 1/L (reduced); null: none.'}
            modes: {type: string, enum: [continuum, free, hinged], description: 'How the modes are treated (see the enum).'}
        - type: object
          required: [kind, q, eps, modes]
          additionalProperties: false
          properties:
            kind: {const: table, description: 'The spectrum''s family.'}
            q: {$ref: '#/components/schemas/NumberArray', description: 'Wave numbers (1/length).'}
            eps: {$ref: '#/components/schemas/NumberArray', description: 'Stored length per wave number ε⁰ at each q (length).'}
            modes: {const: continuum, description: 'How the modes are treated (see the enum).'}
    Tension:
      type: object
      required: [meta, spectrum, L, tau, zeta_hat, s, Phi, tension, release,
                 Phi_bulk, tension_bulk, Phi_mid, tension_mid,
                 alpha_bulk, Q_bulk, lambda, lambda_def, lambda_over_L, tau_f, delta_R, delta_RG,
                 Phi_prime_0, w2, bending_energy, dissipation, ends_independent, mid_deficit,
                 regime, mode_spectrum, accuracy]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        spectrum: {$ref: '#/components/schemas/TensionSpectrum'}
        L: {type: number, description: 'The rod length asked, in the reduced length unit.'}
        tau: {type: number, description: 'The reduced time asked, τ = κt/ζ⊥ (length⁴).'}
        zeta_hat: {type: number, description: 'ζ∥/ζ⊥ used, 1.'}
        s: {$ref: '#/components/schemas/NumberArray', description: 'Arc length, 0 ≤ s ≤ L (length).'}
        Phi: {$ref: '#/components/schemas/ValueArray', description: 'Φ(s, τ) = ∫₀^τ φ dτ, the time-integrated tension (length²), on s.'}
        tension: {$ref: '#/components/schemas/ValueArray', description: 'φ(s, τ) = ∂Φ/∂τ = f/κ, the coarse-grained tension (> 0 compressive, 1/length²), on s.'}
        release: {$ref: '#/components/schemas/ValueArray', description: 'Δε_l(s, τ) = I(Φ(s), τ) = Φ''''/ζ̂ (Eq. coarse-graining): the change of stored length per length (1), < 0 where released, on s.'}
        Phi_bulk: {$ref: '#/components/schemas/Value', description: 'Bulk value (L → ∞): the root Φ_b of I(Φ, τ) = 0 (length²).'}
        tension_bulk: {$ref: '#/components/schemas/Value', description: 'φ_b = dΦ_b/dτ (1/length²); √(α_β/τ) for a power law without cutoffs, 1 < β < 3.'}
        Phi_mid: {$ref: '#/components/schemas/Value', description: 'Φ(L/2) (length²).'}
        tension_mid: {$ref: '#/components/schemas/Value', description: 'φ(L/2) (1/length²).'}
        alpha_bulk: {type: number, description: 'Φ_b²/(4τ), 1.'}
        Q_bulk: {type: number, description: 'The characteristic wave number √(Φ_b/(2τ)) (1/length).'}
        lambda: {$ref: '#/components/schemas/Value', description: 'Boundary-layer width (see lambda_def), length.'}
        lambda_def:
          type: string
          enum: [lambda-beta, b-of-t, general]
          description: 'Eq. lambda-beta (power law, 1 < β < 3), Eq. b-of-t (β ≤ 1), or λ² = 2Φ_b/(ζ̂|I(0, τ)|) (tables, β ≥ 3).'
        lambda_over_L: {type: number, description: 'λ/L, 1.'}
        tau_f:
          oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}]
          description: 'Crossover time, λ(τ_f) = L (Eq. tension-rel-time), length⁴; null when it cannot be found (see tau_f_detail).'

        tau_f_detail: {type: string, description: 'Why tau_f is null (present only then).'}
        delta_R: {$ref: '#/components/schemas/Value', description: 'δR∥ = 2Φ′(0)/ζ̂ = −∫₀ᴸ I(Φ(s), τ) ds, the stored length released (Eqs. del-r-exact, rparsum; signs corrected, docs/PAPER-ERRATA.md).'}
        delta_RG: {$ref: '#/components/schemas/Value', description: 'δR_G∥ = 2√3/(ζ̂L²) ∫₀ᴸ Φ ds (Eq. dtrg2 to leading order, with the factor 1/ζ̂ the paper drops); 2√3Φ_b/(ζ̂L) ∝ τ^{1/2} while λ ≪ L.'}
        Phi_prime_0: {$ref: '#/components/schemas/Value', description: 'dΦ/ds at s = 0 (length).'}
        w2:
          oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}]
          description: 'w² = L⁻¹∫r⊥² ds = (2/L)∫ds Σ_n ε_n(s)/k_n² over the free rod''s modes (Eq. golubo1), a length²; null with energetics_detail.'
        bending_energy:
          oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}]
          description: 'E/κ = ∫ds ∫q² ε(q, τ; s) dq = ½∫∂I/∂Φ ds (1/length); null with energetics_detail.'
        dissipation:
          oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}]
          description: '−dE/dτ (E in units of κ): what friction dissipates, > 0 (1/length⁵; in W multiply by κ²/ζ⊥); null with energetics_detail.'

        energetics_detail: {type: string, description: 'Why w2, bending_energy and dissipation are null (present only then).'}
        mode_spectrum_detail: {type: string, description: 'Why mode_spectrum is null (present only then).'}
        mode_spectrum:
          type: [object, 'null']
          description: 'ε(k, τ) = ε⁰(k) exp[2k²(Φ(L/2) − k²τ)] at mid-rod (Eq. amplific-fac, Fig. terminal-relaxation); null, with mode_spectrum_detail, where it is not representable (e.g. L ~ 1e300).'
          required: [k, eps, eps0]
          additionalProperties: false
          properties:
            k: {$ref: '#/components/schemas/NumberArray', description: 'Wave numbers (1/length).'}
            eps: {$ref: '#/components/schemas/ValueArray', description: 'ε(k, τ) at L/2 (length), on k.'}
            eps0: {$ref: '#/components/schemas/NumberArray', description: 'ε⁰(k) (length), on k.'}
        ends_independent: {type: boolean, description: 'mid_deficit below 1e-280: each end behaves as that of a semi-infinite rod.'}
        mid_deficit: {type: number, description: '(Φ_b − Φ(L/2))/Φ_b: how far the ends reach into the middle.'}
        regime: {type: [string, 'null'], enum: [I, II, ground, null], description: 'By β: I (β ≤ 1), II (1 < β < 3), ground (β ≥ 3); null for a table spectrum.'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
      if:
        properties:
          tau_f: {type: 'null'}
      then:
        required: [tau_f_detail]
      else:
        not: {required: [tau_f_detail]}
    Amplification:
      type: object
      required: [meta, alpha, u, A, log_A]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        alpha: {type: number, description: 'α_β (or α on a grid), the similarity amplitude, 1.'}
        u: {$ref: '#/components/schemas/NumberArray', description: 'u = q/Q on the grid, 1.'}
        A: {$ref: '#/components/schemas/NumberArray', description: 'Amplification factor A(u) on the grid, 1.'}
        log_A: {$ref: '#/components/schemas/NumberArray', description: 'ln A on the grid, 1.'}
    Observable:
      type: string
      enum: [tension_mid, tension_profile, lambda, delta_R, delta_RG, release_profile, mode_spectrum, w2,
             bending_energy, dissipation]
      description: 'f(L/2) (N, with the bulk value), f(s) on n points of [0, L] (N), λ (m), δR∥ (m), δR_G∥ (m), the stored-length release Δε_l(s) on n points (1), the mode spectrum ε(q, τ) at L/2 on n wave numbers (m), w² (m², Eq. golubo1), the bending energy (J) and the dissipation rate (W).'
    SceneRequest:
      type: object
      description: A rod, a solvent, an initial state, times and observables, in SI units.
      required: [rod, solvent, initial, times, observables]
      additionalProperties: false
      properties:
        rod:
          type: object
          description: 'The contour length, one of the persistence length and the bending stiffness (κ = lp k_B T), and the diameter for slender-body friction.'
          required: [L]
          additionalProperties: false
          properties:
            L: {type: number, exclusiveMinimum: 0, description: 'Contour length, m.'}
            lp: {type: number, exclusiveMinimum: 0, description: 'Persistence length, m.'}
            kappa: {type: number, exclusiveMinimum: 0, description: 'Bending stiffness, J m.'}
            d: {type: number, exclusiveMinimum: 0, description: 'Diameter, m (L/d ≥ 10): ζ⊥ = 4πη/(ln(L/d) + γ⊥), ζ∥ = 2πη/(ln(L/d) + γ∥) (Tirado et al. 1984), the UV cutoff π/d of a thermal spectrum, and the overdamped and continuum checks. Without it ζ⊥ = 4πη, flagged by the friction check.'}
          oneOf:
            - required: [lp]
            - required: [kappa]
        solvent:
          description: 'The solvent: viscosity, temperature and friction.'
          type: object
          required: [eta, T]
          additionalProperties: false
          properties:
            eta: {type: number, exclusiveMinimum: 0, description: 'Viscosity, Pa s.'}
            T: {type: number, exclusiveMinimum: 0, description: 'Temperature, K.'}
            zeta_perp: {type: number, exclusiveMinimum: 0, description: 'Transverse friction per length, Pa s; default from rod.d (slender body), else 4πη.'}
            zeta_hat: {type: number, exclusiveMinimum: 0, maximum: 1, description: 'ζ∥/ζ⊥; default from rod.d, else 1/2.'}
            rho: {type: number, exclusiveMinimum: 0, description: 'Density, kg/m³; default 998.2 (water at 20 °C): the viscous time ρd²/η of the overdamped check.'}
        initial:
          description: The initial spectrum ε⁰(q) (q in 1/m, ε⁰ dq the stored length per length).
          oneOf:
            - type: object
              description: 'A thermal contour (β = 2, Λ = π lp in 3D, 2π lp in 2D); without lp the rod''s own persistence length (equilibrated at the solvent temperature, then relaxing without noise: the quench check says how far that holds); with rod.d and no qmax, qmax = π/d.'
              required: [spectrum]
              additionalProperties: false
              properties:
                spectrum: {const: thermal, description: 'The initial spectrum as understood.'}
                lp: {type: number, exclusiveMinimum: 0, description: m.}
                dims: {type: integer, enum: [2, 3], default: 3, description: 'Transverse components: 3 (in space) or 2 (in a plane).'}
                qmin: {type: number, minimum: 0, description: '1/m; 0 = none.'}
                qmax: {type: number, minimum: 0, description: '1/m; 0 = none.'}
            - type: object
              description: 'ε⁰ = Λ^{1−β} q^−β.'
              required: [spectrum, beta, Lambda]
              additionalProperties: false
              properties:
                spectrum: {const: power, description: 'The initial spectrum as understood.'}
                beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
                Lambda: {type: number, exclusiveMinimum: 0, description: m.}
                qmin: {type: number, minimum: 0, description: '1/m; 0 = none.'}
                qmax: {type: number, minimum: 0, description: '1/m; 0 = none.'}
            - type: object
              description: Points q (1/m, increasing) and ε⁰ (m), log-log interpolated, zero outside.
              required: [spectrum, q, eps]
              additionalProperties: false
              properties:
                spectrum: {const: table, description: 'The initial spectrum as understood.'}
                q: {type: array, minItems: 2, maxItems: 100000, items: {type: number, exclusiveMinimum: 0}, description: 'Wave numbers (1/length).'}
                eps: {type: array, minItems: 2, maxItems: 100000, items: {type: number, exclusiveMinimum: 0}, description: 'Stored length per wave number ε⁰ at each q (length).'}
        times:
          type: array
          description: Times in seconds.
          minItems: 1
          maxItems: 10000
          items: {type: number, exclusiveMinimum: 0}
        observables:
          description: 'The observables asked, in the order of the enum.'
          type: array
          minItems: 1
          items: {$ref: '#/components/schemas/Observable'}
        n: {type: integer, minimum: 2, maximum: 100000, default: 21, description: 'Points of a tension or release profile on [0, L], or of the mode spectrum (a JSON integer).'}
        tol: {type: number, minimum: 1.0e-15, maximum: 0.1, default: 1.0e-8, description: Relative tolerance.}
        verify:
          description: 'Check the scene against a direct simulation (as `/simulate`) of the same rod, spectrum and times, simulating exactly the effects the classification says matter at each time (times that ask the same share one run): the upper and lower cutoffs as the scene decides them, the friction anisotropy when 10 × the stored length ≥ tol, two transverse components for a 3D thermal rod, the longitudinal bending terms with the anisotropy (also of relative size ε); free ends, end interaction and discreteness are always in the simulated finite rod; thermal noise is simulated at the solvent''s temperature when the scene''s quench check says its stored length is not negligible (eps_thermal(Q)/eps0(Q) ≥ tol/10), else left out with that criterion. Each run''s estimated cost is held against what the compute deadline leaves: the realisations are reduced to fit, and a time whose run does not fit with one says so.'
          oneOf:
            - {const: simulate}
            - type: object
              required: [method]
              additionalProperties: false
              properties:
                method: {const: simulate, description: 'The method (see the enum), in words.'}
                realisations: {type: integer, minimum: 1, maximum: 10000, default: 16, description: 'Number of independent realisations of the ensemble.'}
                seed: {type: integer, minimum: 0, default: 1, description: 'Seed of the random initial amplitudes (bit-for-bit reproducible).'}
                tol: {type: number, minimum: 1.0e-12, maximum: 0.1, default: 1.0e-4, description: 'The integrator''s local tolerance.'}
    Value:
      type: object
      description: 'The one shape of a number with its error estimate (docs/API.md "Names"): `value` in the unit of the member that holds it, `error` its absolute error estimate in the same unit.'
      required: [value, error]
      additionalProperties: false
      properties:
        value: {type: number, description: 'The number, in the unit of the member.'}
        error: {type: number, minimum: 0, description: 'Its absolute error estimate, same unit.'}
    ValueArray:
      type: object
      description: 'An array quantity with its error estimates: `value[i]` ± `error[i]`, both as long as the grid beside them (CSV: columns NAME and NAME_err).'
      required: [value, error]
      additionalProperties: false
      properties:
        value: {$ref: '#/components/schemas/NumberArray', description: 'The numbers, in the unit of the member.'}
        error: {$ref: '#/components/schemas/NumberArray', description: 'Their absolute error estimates, same unit.'}
    Effect:
      type: object
      required: [effect, size, criterion]
      additionalProperties: false
      properties:
        effect: {type: string, enum: [free ends, end interaction, discreteness, upper cutoff, lower cutoff], description: 'The effect''s name.'}
        size: {type: number, minimum: 0, description: 'Estimated relative size on the requested observables (skipped when 10 × size < tol).'}
        criterion: {type: string, description: 'The numbers that decided it, in words.'}
    Check:
      type: object
      description: 'A validity condition of the theory at that time; a time that fails one is still answered. "x ≫ y" means x ≥ 10y.'
      required: [assumption, holds, value, criterion]
      additionalProperties: false
      properties:
        assumption: {type: string, enum: [weakly bending, length-scale separation, overdamped, continuum, quench, friction], description: 'The assumption checked.'}
        holds: {type: [boolean, 'null'], description: null when it cannot be checked (the criterion says what is missing).}
        value: {type: [number, 'null'], description: 'The ratio that decided it.'}
        criterion: {type: string, description: 'The numbers that decided it, in words.'}
    SceneTime:
      oneOf:
        - type: object
          description: A time that was solved; the requested observables are present.
          required: [t, tau, stage, regime, regime_criterion, beta_eff, modes, method, lambda_over_L,
                     tau_over_tau_f, live_modes, alpha_bulk, alpha_c, effects, checks]
          additionalProperties: false
          properties:
            t: {type: number, description: s.}
            tau: {type: number, description: 'τ = κt/ζ⊥, m⁴.'}
            stage: {type: string, enum: [bulk power law, boundary layers, overlapping layers, terminal relaxation], description: 'By the physics, never by tol: terminal if τ > τ_f; else λ/L ≤ 1/20 bulk, ≤ 1/4 boundary layers, else overlapping.'}
            regime: {type: string, enum: [I, II, ground, cutoff, transient], description: 'cutoff: q_max τ^{1/4} < 1 (Eq. cut-off-condition fails); ground: β ≥ 3 or q_min τ^{1/4} > 1; β ≤ 1: I if α_bulk ≥ α_c(β), else transient; otherwise II.'}
            regime_criterion: {type: string, description: The numbers that decided the regime.}
            beta_eff: {type: number, description: 'Local exponent of ε⁰ at q ~ τ^{−1/4} (β of a power law).'}
            modes: {type: string, enum: [continuum, discrete], description: 'discrete with fewer than 3 live modes.'}
            method:
              description: 'The cheapest valid method used, in words.'
              type: string
              enum: ['similarity solutions (alpha_beta, type II boundary layer)', bulk root of the continuum constraint,
                     general adiabatic solver (energy integral),
                     general adiabatic solver (energy integral) over the free rod's modes]
            lambda_over_L: {type: number, description: 'λ/L, 1.'}
            tau_over_tau_f: {type: [number, 'null'], description: 'τ/τ_f, 1; null when τ_f was not found.'}
            live_modes: {type: number, description: 'Free-rod modes k_n below √2 Q: √2QL/π − 1/2.'}
            alpha_bulk: {type: number, description: 'Φ_b²/(4τ).'}
            alpha_c: {type: number, description: 'The type I existence bound α_c(β) (β < 1; 0 otherwise).'}
            lambda: {$ref: '#/components/schemas/Value'}
            tension_mid: {$ref: '#/components/schemas/Value'}
            tension_bulk: {$ref: '#/components/schemas/Value'}
            tension_profile:
              description: 'The tension profile f(s) at L/2''s time, {s, tension{value, error}}.'
              type: object
              required: [s, tension]
              additionalProperties: false
              properties:
                s: {$ref: '#/components/schemas/NumberArray', description: 'Arc length, m.'}
                tension: {$ref: '#/components/schemas/ValueArray', description: 'Tension f(s) = κφ(s), N (> 0 compressive), on s.'}
            delta_R: {$ref: '#/components/schemas/Value'}
            delta_RG: {$ref: '#/components/schemas/Value'}
            w2: {$ref: '#/components/schemas/Value'}
            bending_energy: {$ref: '#/components/schemas/Value'}
            dissipation: {$ref: '#/components/schemas/Value'}
            release_profile:
              description: 'Released stored length per length Δε_l(s) at the time, {s, release{value, error}}.'
              type: object
              required: [s, release]
              additionalProperties: false
              properties:
                s: {$ref: '#/components/schemas/NumberArray', description: 'Arc length, m.'}
                release: {$ref: '#/components/schemas/ValueArray', description: 'Δε_l(s), stored length per length, 1 (< 0 where released), on s.'}
            mode_spectrum:
              description: 'ε(q, τ) at L/2 with ε⁰(q), {q, eps{value, error}, eps0}.'
              type: object
              required: [q, eps, eps0]
              additionalProperties: false
              properties:
                q: {$ref: '#/components/schemas/NumberArray', description: 'Wave numbers, 1/m.'}
                eps: {$ref: '#/components/schemas/ValueArray', description: 'ε(q, τ) at L/2, m, on q.'}
                eps0: {$ref: '#/components/schemas/NumberArray', description: 'ε⁰(q), m, on q.'}
            effects:
              description: 'Which effects were included or simulated, and which left out and why.'
              type: object
              required: [included, skipped]
              additionalProperties: false
              properties:
                included: {type: array, items: {$ref: '#/components/schemas/Effect'}, description: 'Effects included, each with its size and criterion.'}
                skipped: {type: array, items: {$ref: '#/components/schemas/Effect'}, description: 'Effects skipped, each with its size and criterion.'}
            checks: {type: array, items: {$ref: '#/components/schemas/Check'}, description: 'Validity conditions of the theory at this time.'}
            verify: {$ref: '#/components/schemas/SceneVerifyTime'}
        - type: object
          description: A time that could not be solved.
          required: [t, tau, error]
          additionalProperties: false
          properties:
            t: {type: number, description: 'Time, s.'}
            tau: {type: number, description: 'Reduced time τ = κt/ζ⊥ (length⁴).'}
            verify: {$ref: '#/components/schemas/SceneVerifyTime'}
            error:
              description: 'Absolute error estimate, same unit as the value.'
              type: object
              required: [type, detail]
              additionalProperties: false
              properties:
                type: {type: string, enum: [outside-domain, no-solution, tolerance-not-met, out-of-range, not-converged, overloaded, invalid-parameter], description: 'The problem type of this time (as the problem types of whole requests).'}
                detail: {type: string, description: 'What went wrong, in words.'}
    SceneSpectrum:
      type: object
      description: The initial spectrum as understood (thermal without lp has the rod's).
      discriminator: {propertyName: kind}
      oneOf:
        - type: object
          required: [kind, beta, Lambda, lp, dims, qmin, qmax]
          additionalProperties: false
          properties:
            kind: {const: thermal, description: The initial spectrum.}
            beta: {const: 2, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
            Lambda: {type: number, description: 'π lp (dims 3) or 2π lp (dims 2), m.'}
            lp: {type: number, description: 'Persistence length κ/(k_BT) (length).'}
            dims: {type: integer, enum: [2, 3], description: 'Transverse components of the thermal contour: 3 (a rod in space) or 2 (in a plane).'}
            qmin: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Lower cutoff, 1/m; null: none.'}
            qmax: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Upper cutoff, 1/m; null: none (thermal with rod.d: π/d).'}
        - type: object
          required: [kind, beta, Lambda, qmin, qmax]
          additionalProperties: false
          properties:
            kind: {const: power, description: The initial spectrum.}
            beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
            Lambda: {type: number, description: 'Length Λ of ε⁰(q) = (Λq)^−β/… (length); thermal: π lp (dims 3), 2π lp (dims 2).'}
            qmin: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Lower cutoff, 1/m; null: none.'}
            qmax: {type: [number, 'null'], exclusiveMinimum: 0, description: 'Upper cutoff, 1/m; null: none (thermal with rod.d: π/d).'}
        - type: object
          required: [kind, q, eps]
          additionalProperties: false
          properties:
            kind: {const: table, description: The initial spectrum.}
            q: {$ref: '#/components/schemas/NumberArray', description: 'Wave numbers (1/length).'}
            eps: {$ref: '#/components/schemas/NumberArray', description: 'Stored length per wave number ε⁰ at each q (length).'}
    Scene:
      type: object
      required: [meta, units, spectrum, tol, tau_f, t_f, lambda_def, stored_length, observables, times]
      if:
        properties:
          tau_f: {type: 'null'}
      then:
        required: [tau_f_detail]
      else:
        not: {required: [tau_f_detail]}
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        units:
          type: object
          description: The conversion (units.h) in SI.
          required: [L, kappa, lp, T, eta, zeta_perp, zeta_par, zeta_hat, tau_per_second, friction, d,
                     viscous_time, rho]
          additionalProperties: false
          properties:
            L: {type: number, description: m.}
            kappa: {type: number, description: J m.}
            lp: {type: number, description: m.}
            T: {type: number, description: K.}
            eta: {type: number, description: Pa s.}
            zeta_perp: {type: number, description: Pa s.}
            zeta_par: {type: number, description: 'ζ̂ ζ⊥, Pa s.'}
            zeta_hat: {type: number, description: 'Friction anisotropy ζ∥/ζ⊥, 1.'}
            tau_per_second: {type: number, description: 'κ/ζ⊥, m⁴/s.'}
            friction: {type: string, enum: [slender body, given, free draining], description: 'Which rule gave ζ⊥ and ζ̂.'}
            d: {type: [number, 'null'], description: 'Diameter, m.'}
            viscous_time: {type: [number, 'null'], description: 'ρd²/η, s.'}
            rho: {type: number, description: 'Solvent density, kg/m³.'}
        spectrum: {$ref: '#/components/schemas/SceneSpectrum'}
        tol: {type: number, description: 'The requested relative tolerance.'}
        tau_f: {oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}], description: 'λ(τ_f) = L, m⁴; null if not found.'}
        t_f: {oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}], description: 'τ_f in seconds.'}
        tau_f_detail: {type: string, description: 'Why there is no τ_f (present only then).'}
        lambda_def: {type: string, enum: [lambda-beta, b-of-t, general], description: 'Which definition of λ (see /tension).'}
        stored_length: {type: number, minimum: 0, description: 'Stored length ∫ ε⁰ dq over the rod''s modes (q ≥ π/L; 0 if it diverges): the weakly bending parameter.'}
        observables: {type: array, items: {$ref: '#/components/schemas/Observable'}, description: 'The observables asked, in the order of the enum.'}
        times: {type: array, items: {$ref: '#/components/schemas/SceneTime'}, description: 'One entry per requested time, in the order asked.'}
        verification:
          type: object
          description: 'With "verify": the simulation runs (one per set of simulated effects).'
          required: [method, seed, tol, runs]
          additionalProperties: false
          properties:
            method: {const: simulate, description: 'The method (see the enum), in words.'}
            seed: {type: integer, description: 'Seed of the random initial amplitudes (bit-for-bit reproducible).'}
            tol: {type: number, description: 'The requested relative tolerance.'}
            runs:
              description: 'One entry per set of simulated effects.'
              type: array
              items:
                type: object
                required: [M, realisations, components, anisotropy, qmin, qmax, noise_lp, times, estimated_seconds, steps, status]
                additionalProperties: false
                properties:
                  M: {type: integer, description: 'Grid intervals: resolving 8 τ_min^{−1/4} and a simulated qmax (at most 8192).'}
                  realisations: {type: integer, description: 'As asked, or fewer to fit the deadline (0: not one fits).'}
                  components: {type: integer, enum: [1, 2], description: 'Transverse components simulated (1 or 2).'}
                  anisotropy: {type: boolean, description: 'Whether friction anisotropy was simulated.'}
                  qmin: {type: [number, 'null'], description: '1/m of the simulated spectrum; null: none (the rod''s lowest mode).'}
                  qmax: {type: [number, 'null'], description: '1/m; null: none (the grid''s cutoff).'}
                  noise_lp: {type: [number, 'null'], description: 'm: the thermal noise simulated at the solvent''s temperature, at this persistence length; null: none (the quench check says it is negligible).'}
                  times: {type: integer, description: 'One entry per requested time, in the order asked.'}
                  estimated_seconds: {type: number, description: 'Estimated compute time, s.'}
                  steps: {type: integer, description: 'Accepted time steps.'}
                  status: {type: string, description: 'ok, or the problem type of its failure.'}
    SimulateRequest:
      type: object
      description: A rod, an initial state, times and observables, in reduced units (κ = ζ⊥ = 1).
      required: [rod, initial, times, observables]
      additionalProperties: false
      properties:
        rod:
          description: 'The rod as understood.'
          type: object
          required: [L]
          additionalProperties: false
          properties:
            L: {type: number, exclusiveMinimum: 0, maximum: 1.0e+12, description: 'Contour length.'}
            M: {type: integer, minimum: 8, maximum: 1048576, default: 256, description: 'Grid intervals (ds = L/M).'}
            ends: {type: string, enum: [free, hinged], default: free, description: 'Free ends (Eq. free-bc) or hinged between immobile walls (Sec. lin: the confined rod).'}
            zeta: {type: number, exclusiveMinimum: 0, maximum: 1, default: 0.5, description: 'ζ∥/ζ⊥.'}
        initial:
          description: 'The initial state.'
          oneOf:
            - type: object
              description: 'The confined rod''s spectra (as `/bulk`) over the sine modes q_n = nπ/L, n = 1 .. n_max (n_max < rod.M), normalised to the stored length eps0 per length.'
              required: [modes, n_max, eps0]
              additionalProperties: false
              properties:
                modes: {type: string, enum: [flat, power, peaked], description: 'How the modes are treated (see the enum).'}
                n_max: {type: integer, minimum: 1, description: 'The highest mode number N of the mode spectrum (the paper''s N; 1), below rod.M. (Called `N` before v1: that name is a 400 that names this one.)'}
                eps0: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 0.1, description: 'Initial stored length ε⁰ (per mode or at q), in the unit of the spectrum.'}
                beta: {type: number, description: 'power: ε⁰_n ∝ n^−β.'}
                n0: {type: number, description: 'peaked: centre.'}
                w: {type: number, exclusiveMinimum: 0, description: 'peaked: width.'}
                random: {type: boolean, default: false, description: 'Gaussian amplitudes with these means instead of deterministic ones.'}
            - type: object
              description: 'ε⁰ = Λ^{1−β} q^−β as Gaussian random modes q_k = kπ/L (k < M).'
              required: [spectrum, beta, Lambda]
              additionalProperties: false
              properties:
                spectrum: {const: power, description: 'The initial spectrum as understood.'}
                field: {type: string, enum: [uniform, bending_modes], default: uniform, description: 'Free ends: the random field that carries ε⁰(q) — uniform, the cos and sin modes kπ/L of the 2L-periodic extension (the theory''s statistically uniform field), or bending_modes, the free rod''s own bending modes with ⟨a_n²⟩ = 2ε⁰(k_n)(π/L)/(d q̃_n²) (equipartition for a thermal spectrum; they store 1 + 6/(k_n L) of their bulk share near the ends, docs/SIMULATION.md).'}
                beta: {type: number, description: 'Exponent β of the initial spectrum ε⁰ ∝ q^−β (or n^−β), 1.'}
                Lambda: {type: number, exclusiveMinimum: 0, description: 'Length Λ of ε⁰(q) = (Λq)^−β/… (length); thermal: π lp (dims 3), 2π lp (dims 2).'}
                qmin: {type: number, minimum: 0, description: 'Lower cutoff of ε⁰(q) (1/length); null or absent: none.'}
                qmax: {type: number, minimum: 0, description: 'Upper cutoff of ε⁰(q) (1/length); null or absent: none.'}
            - type: object
              description: 'Thermal: β = 2, Λ = π lp (dims 3) or 2π lp (dims 2).'
              required: [spectrum, lp]
              additionalProperties: false
              properties:
                spectrum: {const: thermal, description: 'The initial spectrum as understood.'}
                field: {type: string, enum: [uniform, bending_modes], default: uniform, description: 'Free ends: the random field that carries ε⁰(q) — uniform, the cos and sin modes kπ/L of the 2L-periodic extension (the theory''s statistically uniform field), or bending_modes, the free rod''s own bending modes with ⟨a_n²⟩ = 2ε⁰(k_n)(π/L)/(d q̃_n²) (equipartition for a thermal spectrum; they store 1 + 6/(k_n L) of their bulk share near the ends, docs/SIMULATION.md).'}
                lp: {type: number, exclusiveMinimum: 0, description: 'Persistence length κ/(k_BT) (length).'}
                dims: {type: integer, enum: [2, 3], default: 3, description: 'Transverse components of the thermal contour: 3 (a rod in space) or 2 (in a plane).'}
                qmin: {type: number, minimum: 0, description: 'Lower cutoff of ε⁰(q) (1/length); null or absent: none.'}
                qmax: {type: number, minimum: 0, description: 'Upper cutoff of ε⁰(q) (1/length); null or absent: none.'}
            - type: object
              description: 'Points q (increasing) and ε⁰, log-log interpolated, zero outside.'
              required: [spectrum, q, eps]
              additionalProperties: false
              properties:
                spectrum: {const: table, description: 'The initial spectrum as understood.'}
                field: {type: string, enum: [uniform, bending_modes], default: uniform, description: 'Free ends: the random field that carries ε⁰(q) — uniform, the cos and sin modes kπ/L of the 2L-periodic extension (the theory''s statistically uniform field), or bending_modes, the free rod''s own bending modes with ⟨a_n²⟩ = 2ε⁰(k_n)(π/L)/(d q̃_n²) (equipartition for a thermal spectrum; they store 1 + 6/(k_n L) of their bulk share near the ends, docs/SIMULATION.md).'}
                q: {type: array, minItems: 2, maxItems: 100000, items: {type: number, exclusiveMinimum: 0}, description: 'Wave numbers (1/length).'}
                eps: {type: array, minItems: 2, maxItems: 100000, items: {type: number, exclusiveMinimum: 0}, description: 'Stored length per wave number ε⁰ at each q (length).'}
            - type: object
              description: 'An explicit contour: (M + 1) × components numbers, node by node.'
              required: [contour]
              additionalProperties: false
              properties:
                contour: {type: array, minItems: 9, items: {type: number}, description: 'An explicit initial contour.'}
        times: {type: array, description: 'Reduced times τ, increasing.', minItems: 1, maxItems: 1000, items: {type: number, exclusiveMinimum: 0}}
        observables:
          description: 'The observables asked (each becomes the member of that name of every time; see SimTime). Named in the v1 vocabulary: the tension φ is `tension`, its time integral Φ `Phi`; the names of before v1 (`phi_mean`, `phi_mid`, `phi_profile`) are a 400 that names the new one.'
          type: array
          minItems: 1
          maxItems: 64
          items: {type: string, enum: [tension_mean, tension_mid, Phi_mid, width, delta_R, delta_RG, w2, stored, tension_profile, Phi_profile, eps_profile, mode_spectrum]}
        realisations: {type: integer, minimum: 1, maximum: 1000000, default: 1, description: 'Number of independent realisations of the ensemble.'}
        seed: {type: integer, minimum: 0, maximum: 9007199254740992, default: 1, description: 'Seed of the random initial amplitudes (bit-for-bit reproducible).'}
        effects:
          type: array
          maxItems: 16
          description: 'Off unless asked for: anisotropy (the term +(1−ζ̂)∫r⊥''∂τr⊥ of Eq. tension-integral-eq, the sign corrected: docs/PAPER-ERRATA.md), two_components (a second transverse component), longitudinal_bending (the terms −r∥'''''''' − (φr∥'')'' of Eq. parallel-eq-motion, O(ε)), thermal_noise (the solvent''s random force, ⟨ξξ⟩ = 2k_BTζ⊥δδ, at `noise.lp`, or at a thermal initial spectrum''s lp when `noise` is absent: without either a 400).'
          items: {type: string, enum: [anisotropy, two_components, thermal_noise, longitudinal_bending]}
        noise:
          description: 'Thermal noise during relaxation (implies `thermal_noise`). A shorter lp than the rod is a 422 (not weakly bent at equilibrium).'
          type: object
          required: [lp]
          additionalProperties: false
          properties:
            lp: {type: number, exclusiveMinimum: 0, description: 'Persistence length κ/(k_BT) in the rod''s length unit (≥ rod.L), per transverse component.'}
        tol: {type: number, minimum: 1.0e-12, maximum: 0.1, default: 1.0e-6, description: 'Local relative error per step of the adaptive integrator.'}
        max_steps: {type: integer, minimum: 1, description: 'Step limit per realisation (default 1e6).'}
        theory: {type: boolean, default: true, description: 'Compute the theory''s prediction side by side.'}
        theory_tol: {type: number, minimum: 1.0e-15, maximum: 0.1, default: 1.0e-8, description: 'Relative tolerance of the theory''s solvers.'}
        integrator: {type: string, enum: [extrapolation, ark, ark5], default: extrapolation, description: 'The time integrator (docs/SIMULATION.md): extrapolation (extrapolated linearly implicit Euler, order 4), ark (ARK4(3)6L[2]SA) or ark5 (ARK5(4)8L[2]SAb), all adaptive with an embedded error estimate; ark and ark5 take fewer steps on most rods (bench/results/simulate.md). Not used with thermal noise, which has its own fixed-step scheme.'}
    SimScalar:
      type: object
      description: 'An ensemble mean with its standard error (`error`), the theory''s prediction (null where there is none: `why`), z = (value − theory)/√(error² + theory.error²) (null with one realisation: no statistical error), rel = (value − theory)/|theory|.'
      required: [value, error, theory, z, rel]
      additionalProperties: false
      properties:
        value: {type: number, description: 'The number (ensemble mean for a simulation), in the unit of the member.'}
        error: {type: number, minimum: 0, description: 'Absolute error estimate, same unit as the value.'}
        theory: {oneOf: [{$ref: '#/components/schemas/Value'}, {type: 'null'}], description: 'The theory''s prediction for the same rod, spectrum and time, or null (see why).'}
        z: {type: [number, 'null'], description: '(simulated − theory)/combined standard error; null when the error is 0.'}
        rel: {type: [number, 'null'], description: '(simulated − theory)/theory, 1.'}
        why: {type: string, description: 'Why, in words.'}
    SimProfile:
      type: object
      description: 'Ensemble mean and standard error at the edge midpoints `s`.'
      required: [mean, sem]
      additionalProperties: false
      properties:
        mean: {$ref: '#/components/schemas/NumberArray', description: 'Ensemble mean.'}
        sem: {$ref: '#/components/schemas/NumberArray', description: 'Standard error of the ensemble mean.'}
    SimTime:
      type: object
      required: [tau]
      additionalProperties: false
      properties:
        tau: {type: number, description: 'Reduced time τ = κt/ζ⊥ (length⁴).'}
        theory:
          description: 'The theory''s prediction for the same rod, spectrum and time, or null (see why).'
          type: object
          required: [solver, dropped]
          additionalProperties: false
          properties:
            solver: {type: string, enum: [adiabatic, adiabatic (free modes), confined, discrete bulk, bulk, none], description: 'Which of libbuckle''s solvers made the prediction (adiabatic (free modes): over the free rod''s bending modes, with field bending_modes).'}
            dropped: {type: number, minimum: 0, description: 'Relative size of the terms the leading-order theory drops (the stored length per length).'}
            why: {type: string, description: 'Why solver is none.'}
        tension_mean: {$ref: '#/components/schemas/SimScalar', description: 'The tension φ averaged along the rod, (1/L)∫φ ds (1/length²).'}
        tension_mid: {$ref: '#/components/schemas/SimScalar', description: 'The tension φ in the middle: its mean over the middle quarter of the rod (1/length²).'}
        Phi_mid: {$ref: '#/components/schemas/SimScalar', description: 'The time-integrated tension Φ = ∫₀^τ φ dτ in the middle: its mean over the middle quarter of the rod (length²).'}
        width: {$ref: '#/components/schemas/SimScalar', description: 'Boundary-layer width ∫₀^{L/2} (1 − Φ/Φ_mid) ds, the mean of both ends; 0 for hinged ends (length).'}
        delta_R: {$ref: '#/components/schemas/SimScalar', description: 'δR∥ = −∫(ε − ε(0)) ds, the stored length released (length).'}
        delta_RG: {$ref: '#/components/schemas/SimScalar', description: 'R_G,∥(τ) − R_G,∥(0), the change of the longitudinal radius of gyration (length).'}
        w2: {$ref: '#/components/schemas/SimScalar', description: 'w² = (1/L)∫|r⊥ − ⟨r⊥⟩|² ds, the mean squared transverse amplitude (length²).'}
        stored: {$ref: '#/components/schemas/SimScalar', description: 'The stored length per length (1/L)∫ε ds (1).'}
        tension_profile: {$ref: '#/components/schemas/SimProfile', description: 'The tension φ(s) at the edge midpoints s (1/length²).'}
        Phi_profile: {$ref: '#/components/schemas/SimProfile', description: 'The time-integrated tension Φ(s) at the edge midpoints s (length²).'}
        eps_profile: {$ref: '#/components/schemas/SimProfile', description: 'The stored length per length ε(s) at the edge midpoints s (1).'}
        mode_spectrum: {$ref: '#/components/schemas/SimModes', description: 'The stored length per length of each of the rod''s own modes (1).'}
    SimModes:
      type: object
      description: 'The mode spectrum: the contour''s least-squares amplitudes a_n on the rod''s own modes — the free rod''s bending modes W_n (k_n from cos(k_n L) cosh(k_n L) = 1, n ≤ M/2) for free ends, the sines (n ≤ M − 1) between walls — as the stored length ε_n = u_n Σ|a_n|², u_n = q̃_n²/2 (bending modes, mean square 1) or q̃_n²/4 (sines), q̃_n = (2/ds) sin(k_n ds/2): the theory''s ε(k_n, τ). Ensemble mean and standard error per mode.'
      required: [mean, sem, k]
      additionalProperties: false
      properties:
        theory:
          description: 'With "theory": the theory''s ε_n(τ) beside each mode (bk_sim_theory_modes, include/buckle/sim.h; docs/SIMULATION.md): free ends, ε⁰(k_n)π/L times the rod average of A(q̃_n, τ; Φ(s, τ)) over the adiabatic solver''s profile; hinged ends, the confined-rod solver''s own ε_n (mode spectra) or the discrete bulk root (ε⁰(q)). Null, with `why`, where no theory answers (an explicit contour, a free rod with mode spectra).'
          oneOf:
            - type: 'null'
            - type: object
              required: [solver, value, error]
              additionalProperties: false
              properties:
                solver: {type: string, description: 'adiabatic, adiabatic (free modes), confined, discrete bulk or bulk.'}
                value: {$ref: '#/components/schemas/NumberArray', description: 'The predicted ε_n per mode (1).'}
                error: {$ref: '#/components/schemas/NumberArray', description: 'Its absolute error estimate, 2 q̃_n² ε_n δΦ (1).'}
        z:
          description: '(sim − theory)/√(sem² + error² + (ε_mach max)²) per mode; null for a mode not compared (see `why`) and for one realisation (no standard error); null as a whole without a theory.'
          oneOf:
            - type: 'null'
            - type: array
              items: {type: [number, 'null']}
        compared: {type: integer, minimum: 0, description: 'Modes with a prediction to compare.'}
        beyond_3se: {type: integer, minimum: 0, description: 'Of those, how many with |z| > 3 (more than one realisation only).'}
        why: {type: string, description: 'Why some modes (or all) are not compared: longer than the boundary layer (k_n w < 1), the uniform field within 2π/L of a cutoff, or predicted below the simulation''s floor.'}
        mean: {$ref: '#/components/schemas/NumberArray', description: 'Ensemble mean of ε_n, mode n = 1, 2, … (1).'}
        sem: {$ref: '#/components/schemas/NumberArray', description: 'Standard error of the ensemble mean (1).'}
        k: {$ref: '#/components/schemas/NumberArray', description: 'The modes'' wave numbers k_n (1/length).'}
    Simulate:
      type: object
      required: [meta, rod, realisations, seed, tol, integrator, noise, effects, cost, stats, accuracy, times]
      additionalProperties: false
      properties:
        meta: {$ref: '#/components/schemas/Meta'}
        rod:
          description: 'The rod as understood.'
          type: object
          required: [L, M, ds, ends, components, zeta]
          additionalProperties: false
          properties:
            L: {type: number, description: 'Rod length (reduced length unit, or m for /scene).'}
            M: {type: integer, description: 'Grid intervals along the rod.'}
            ds: {type: number, description: 'Grid spacing L/M (length).'}
            ends: {type: string, enum: [free, hinged], description: 'Boundary conditions at the rod''s ends.'}
            components: {type: integer, enum: [1, 2], description: 'Transverse components simulated (1 or 2).'}
            zeta: {type: number, description: 'Friction anisotropy ζ∥/ζ⊥ used, 1.'}
        realisations: {type: integer, description: 'Number of independent realisations of the ensemble.'}
        seed: {type: integer, description: 'Seed of the random initial amplitudes (bit-for-bit reproducible).'}
        tol: {type: number, description: 'The requested relative tolerance.'}
        integrator: {type: string, enum: [extrapolation, ark, ark5], description: 'The time integrator asked (not used with thermal noise).'}
        noise:
          description: 'The thermal noise simulated, or null (none).'
          oneOf:
            - {type: 'null'}
            - {type: object, required: [lp], additionalProperties: false, properties: {lp: {type: number, description: 'Persistence length κ/(k_BT) of the noise (length unit).'}}}
        effects:
          description: 'Which effects were included or simulated, and which left out and why.'
          type: object
          required: [simulated, left_out]
          additionalProperties: false
          properties:
            simulated: {type: array, items: {type: string, enum: [anisotropy, two_components, thermal_noise, longitudinal_bending]}, description: 'Effects the simulation includes.'}
            left_out:
              description: 'Effects not simulated, each with why.'
              type: array
              items:
                type: object
                required: [effect, why]
                additionalProperties: false
                properties:
                  effect: {type: string, description: 'The effect''s name.'}
                  why: {type: string, description: 'Why, in words.'}
        cost:
          type: object
          description: 'The estimate the request was held against the deadline with.'
          required: [estimated_seconds, estimated_steps]
          additionalProperties: false
          properties:
            estimated_seconds: {type: number, description: 'Estimated compute time, s.'}
            estimated_steps: {type: number, description: 'Per realisation.'}
        stats:
          description: 'Integrator statistics.'
          type: object
          required: [steps, rejected, evals, h_min, h_max]
          additionalProperties: false
          properties:
            steps: {type: integer, description: 'Accepted time steps.'}
            rejected: {type: integer, description: 'Rejected time steps.'}
            evals: {type: integer, description: 'Tension solves.'}
            h_min: {type: number, description: 'Smallest accepted time step (reduced time).'}
            h_max: {type: number, description: 'Largest accepted time step (reduced time).'}
        accuracy: {$ref: '#/components/schemas/Accuracy', description: 'The requested tolerance and the error estimate of the whole answer.'}
        s: {$ref: '#/components/schemas/NumberArray', description: 'Arc length along the rod (length).'}
        times: {type: array, items: {$ref: '#/components/schemas/SimTime'}, description: 'One entry per requested time, in the order asked.'}
    SceneVerifyTime:
      type: object
      description: 'The simulation at this time: the theory''s value (the scene''s), the simulated one (ensemble mean, `error` its standard error), z = (simulated − theory)/√(error² + theory.error²) (null with one realisation), rel; and the effects simulated or left out, each with the criterion that decided it.'
      additionalProperties: false
      properties:
        run: {type: integer, description: 'Index of the simulation run in verification.runs.'}
        values:
          description: 'Each observable: theory beside simulation.'
          type: array
          items:
            type: object
            required: [observable, compared]
            additionalProperties: false
            properties:
              observable: {type: string, description: 'The observable compared.'}
              compared: {type: boolean, description: 'Whether a comparison was made (else why says why).'}
              theory: {$ref: '#/components/schemas/Value'}
              simulated: {$ref: '#/components/schemas/Value'}
              z: {type: [number, 'null'], description: '(simulated − theory)/combined standard error; null when the error is 0.'}
              rel: {type: number, description: '(simulated − theory)/theory, 1.'}
              why: {type: string, description: 'Why, in words.'}
        effects:
          description: 'Which effects were included or simulated, and which left out and why.'
          type: object
          required: [simulated, left_out]
          additionalProperties: false
          properties:
            simulated: {type: array, items: {$ref: '#/components/schemas/VerifyEffect'}, description: 'Effects the simulation includes.'}
            left_out: {type: array, items: {$ref: '#/components/schemas/VerifyEffect'}, description: 'Effects not simulated, each with why.'}
        error:
          description: 'Absolute error estimate, same unit as the value.'
          type: object
          required: [type, detail]
          additionalProperties: false
          properties:
            type: {type: string, description: 'The problem type of the run that failed.'}
            detail: {type: string, description: 'What went wrong, in words.'}
    VerifyEffect:
      type: object
      required: [effect, size, criterion]
      additionalProperties: false
      properties:
        effect: {type: string, enum: [free ends, end interaction, discreteness, upper cutoff, lower cutoff, anisotropy, two components, thermal noise, longitudinal bending], description: 'The effect''s name.'}
        size: {type: number, description: 'Estimated relative size on the observables.'}
        criterion: {type: string, description: 'The numbers that decided it, in words.'}
    Health:
      type: object
      required: [status, version]
      additionalProperties: false
      properties:
        status: {const: ok, description: 'Always `ok` while the daemon serves.'}
        version: {type: string, description: 'The software version.'}
        meta: {$ref: '#/components/schemas/Meta', description: 'The software, version and API of the answer, as on every body.'}
