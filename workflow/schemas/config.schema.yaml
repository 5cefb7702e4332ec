$schema: "https://json-schema.org/draft/2020-12/schema"
description: >-
  Configuration of the replication workflow (config/config.yaml).  Every number must be finite:
  YAML's .nan and .inf pass a JSON Schema number, so replicate.infra.config.non_finite_errors refuses
  them before this schema is read.  Bounds are those of the library function that takes the key.
type: object
additionalProperties: false
required: [folded_chain, peeling, admissibility, chain, bubble, impact, taut_impact, lowering_threshold, vibration,
           refinement, claims, fidelities]

$defs:
  tolerance:
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
    description: a relative error in (0, 0.1]
  folded_chain_numerics:
    type: object
    additionalProperties: false
    required: [route, tolerance, n_output, n_end, y_min, reference_dps, pareto, benchmark]
    properties:
      route:
        type: string
        description: "a route of replicate.continuum.folded_chain.solve: first-integral, ivp:METHOD or regularized:METHOD"
        pattern: "^(first-integral|(ivp|regularized):(RK45|DOP853|LSODA|Radau))$"
      tolerance: {$ref: "#/$defs/tolerance"}
      n_output: {type: integer, minimum: 10, maximum: 1000000, description: "uniform output times, at least 10"}
      n_end: {type: integer, minimum: 0, maximum: 100000, description: "outputs near the end of the fall, 0 or more"}
      y_min:
        type: number
        minimum: 1.0e-100
        exclusiveMaximum: 0.01
        description: >-
          smallest falling length written, as a fraction of l, in [1e-100, 0.01)
          (replicate.continuum.folded_chain.solve: the tip speed's cube overflows far below)
      reference_dps: {type: integer, minimum: 17, maximum: 200, description: "mpmath digits, 17 to 200"}
      pareto:
        type: object
        additionalProperties: false
        required: [methods, rtols, f_values, repeats]
        description: the speed/accuracy study of the routes
        properties:
          methods:
            type: array
            minItems: 1
            items: {type: string, enum: [RK45, DOP853, LSODA, Radau]}
          rtols:
            type: array
            minItems: 1
            items: {type: number, minimum: 2.220446049250313e-14, maximum: 1.0e-3,
                    description: "rtol of the ODE routes of replicate.continuum.folded_chain.solve, in [100 eps, 1e-3]"}
          f_values:
            type: array
            minItems: 1
            items: {type: number, minimum: 0, maximum: 1, description: "dissipation parameter f in [0, 1]"}
          repeats: {type: integer, minimum: 1, maximum: 100}
      benchmark:
        type: object
        additionalProperties: false
        required: [repeats]
        properties:
          repeats: {type: integer, minimum: 1, maximum: 10000}
  count:
    type: integer
    minimum: 3
    maximum: 100000
    description: a number of grid points, 3 to 100000
  peeling_numerics:
    type: object
    additionalProperties: false
    required: [n_theta, n_stiffness, n_beta, reference_dps]
    properties:
      n_theta: {$ref: "#/$defs/count"}
      n_stiffness: {$ref: "#/$defs/count"}
      n_beta: {$ref: "#/$defs/count"}
      reference_dps: {type: integer, minimum: 30, maximum: 200, description: "mpmath digits, 30 to 200"}
  admissibility_numerics:
    type: object
    additionalProperties: false
    required: [n_angles, n_theta, n_speed, n_arch_height, n_arch_speed, arch_tol, n_a_over_h]
    properties:
      n_angles: {type: integer, minimum: 3, maximum: 4001, description: "angles of the n x n sign maps (admissibility.MAX_ANGLES)"}
      n_theta: {$ref: "#/$defs/count"}
      n_speed: {$ref: "#/$defs/count"}
      n_arch_height: {$ref: "#/$defs/count"}
      n_arch_speed: {$ref: "#/$defs/count"}
      arch_tol: {type: number, exclusiveMinimum: 0, maximum: 1.0e-3,
                 description: "tolerance of solve_bvp on the steady arches"}
      n_a_over_h: {$ref: "#/$defs/count"}
  link_counts:
    type: array
    minItems: 2
    items: {type: integer, minimum: 1, maximum: 1000000, description: "numbers of links N >= 1"}
  time_steps:
    type: array
    minItems: 2
    items: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "time steps dt in (0, 0.1]"}
  time_step: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "a time step dt in (0, 0.1]"}
  links: {type: integer, minimum: 1, maximum: 1000000, description: "a number of links N >= 1"}
  chain_numerics:
    type: object
    additionalProperties: false
    required: [hanging, falling, energy, heap, pickup, benchmark]
    properties:
      hanging:
        type: object
        additionalProperties: false
        required: [n_values, modes, n_sim, dt_values]
        description: hanging chain, mode frequencies against the continuum (in N) and the discrete modes (in dt)
        properties:
          n_values: {$ref: "#/$defs/link_counts"}
          modes: {type: integer, minimum: 1, maximum: 10}
          n_sim: {$ref: "#/$defs/links"}
          dt_values: {$ref: "#/$defs/time_steps"}
      falling:
        type: object
        additionalProperties: false
        required: [n_values, n_fixed, dt_fixed, dt_values]
        description: a vertical chain falling onto the floor
        properties:
          n_values: {$ref: "#/$defs/link_counts"}
          n_fixed: {$ref: "#/$defs/links"}
          dt_fixed: {$ref: "#/$defs/time_step"}
          dt_values: {$ref: "#/$defs/time_steps"}
      energy:
        type: object
        additionalProperties: false
        required: [n_links, dt, n_steps, dt_values, t_order]
        description: the conservative (RATTLE) swinging chain
        properties:
          n_links: {$ref: "#/$defs/links"}
          dt: {$ref: "#/$defs/time_step"}
          n_steps: {type: integer, minimum: 100, maximum: 100000000}
          dt_values: {$ref: "#/$defs/time_steps"}
          t_order: {type: number, exclusiveMinimum: 0}
      pickup:
        type: object
        additionalProperties: false
        required: [n_links, t_end, dt_values, ref_factor, load]
        description: the smooth pick-up, RATTLE with the floor against Moreau-Jean, order in dt and energy error
        properties:
          n_links: {$ref: "#/$defs/links"}
          t_end: {type: number, exclusiveMinimum: 0, maximum: 10}
          dt_values: {$ref: "#/$defs/time_steps"}
          ref_factor: {type: integer, minimum: 2, maximum: 1024, description: "reference run at the finest dt over this"}
          load: {type: number, exclusiveMinimum: 0, maximum: 0.9, description: "the energy case's end force over the chain's weight (below 1: part of the chain stays on the floor)"}
      heap:
        type: object
        additionalProperties: false
        required: [n_values, n_fixed, dt_fixed, dt_values]
        description: a chain lifted from a heap, and one pulled along the floor
        properties:
          n_values: {$ref: "#/$defs/link_counts"}
          n_fixed: {$ref: "#/$defs/links"}
          dt_fixed: {$ref: "#/$defs/time_step"}
          dt_values: {$ref: "#/$defs/time_steps"}
      benchmark:
        type: object
        additionalProperties: false
        required: [n_values, link_steps, repeats]
        properties:
          n_values: {$ref: "#/$defs/link_counts"}
          link_steps: {type: integer, minimum: 1000}
          repeats: {type: integer, minimum: 1, maximum: 100}
  contact_numerics:
    type: object
    additionalProperties: false
    required: [n_values, n_fixed, dt_fixed, dt_values, record_dt, max_halvings]
    description: a contact scene's runs, the N series at dt_fixed and the dt series at n_fixed
    properties:
      n_values: {$ref: "#/$defs/link_counts"}
      n_fixed: {$ref: "#/$defs/links"}
      dt_fixed: {$ref: "#/$defs/time_step"}
      dt_values: {$ref: "#/$defs/time_steps"}
      record_dt: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "time between records"}
      max_halvings: {type: integer, minimum: 0, maximum: 10}
  protocol_axis:
    type: object
    additionalProperties: false
    required: [values, fixed]
    description: one axis of a protocol's study, a series through the fixed value
    properties:
      values: {type: array, minItems: 2, items: {$ref: "#/$defs/positive_number"}}
      fixed: {$ref: "#/$defs/positive_number"}
  span_axis:
    type: object
    additionalProperties: false
    required: [values, fixed]
    description: a protocol axis of lengths in units of a, each in (0, 1e4] (replicate.chain_scenes.touchdown.MAX_SPAN)
    properties:
      values: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4}}
      fixed: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4}
  impact_numerics:
    type: object
    additionalProperties: false
    required: [n, dt_values]
    description: the dt series at the bubble's finest N that the impact's force ratio is studied along
    properties:
      n: {$ref: "#/$defs/links"}
      dt_values: {$ref: "#/$defs/time_steps"}
  contact_thresholds:
    type: object
    properties:
      smooth_deg: {type: number, exclusiveMinimum: 0, maximum: 45}
      kink_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
      smooth_narrowing: {type: number, minimum: -1, maximum: 1,
                         description: "a bend narrowing in N at an order below this keeps its length: smooth"}
      falling_ratio: {type: number, exclusiveMinimum: 0, maximum: 1,
                      description: "a jump reading below this fraction of the previous N's is falling, in (0, 1]"}
  line:
    type: object
    additionalProperties: false
    required: [length, height, fairlead, window]
    properties:
      length: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "line length, a (at most 1e4)"}
      height: {type: number, exclusiveMinimum: 0, maximum: 1.0e+4, description: "the fairlead's height at the start, a (at most 1e4)"}
      fairlead: {type: number, minimum: -1.0e+4, maximum: 1.0e+4, description: "the fairlead's x, a (|x| at most 1e4)"}
      window: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "arclength of the touchdown's window"}
      anchored: {type: boolean, default: false, description: "floor end pinned (else held by the tensioner H)"}
  folded_discrete_numerics:
    type: object
    additionalProperties: false
    required: [n_values, gaps, dt_values, schemes, max_halvings, n_fixed, gap_fixed, frames_run, finite_gap]
    properties:
      finite_gap:
        type: object
        additionalProperties: false
        required: [gaps, n_values, dt, dt_check, order_tolerance, resolved_fraction]
        description: the offset of t(0.9 L)/t_ff from the f = 0 continuum against the gap (RATTLE N series)
        properties:
          gaps:
            type: array
            minItems: 3
            items: {type: number, exclusiveMinimum: 0, maximum: 0.2}
          n_values: {$ref: "#/$defs/link_counts"}
          dt: {$ref: "#/$defs/time_step"}
          dt_check: {$ref: "#/$defs/time_step"}
          order_tolerance: {type: number, exclusiveMinimum: 0, description: "|measured p - derived p| within which they agree"}
          resolved_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, description: "a gap enters the fit if its error is below this fraction of its offset"}
      n_fixed: {$ref: "#/$defs/links"}
      gap_fixed: {type: number, exclusiveMinimum: 0, maximum: 0.2}
      frames_run:
        type: object
        additionalProperties: false
        required: [N, gap, dt, scheme]
        description: the release whose frames the snapshots and the animation show (one of the sweep)
        properties:
          N: {$ref: "#/$defs/links"}
          gap: {type: number, exclusiveMinimum: 0}
          dt: {$ref: "#/$defs/time_step"}
          scheme: {type: string, enum: [moreau, moreau-rigid, rattle]}
      n_values: {$ref: "#/$defs/link_counts"}
      gaps:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 0.2, description: "gap between the arms, a fraction of L"}
      dt_values: {$ref: "#/$defs/time_steps"}
      schemes:
        type: array
        minItems: 1
        items: {type: string, enum: [moreau, moreau-rigid, rattle]}
      max_halvings: {type: integer, minimum: 0, maximum: 10}
  peers_numerics:
    type: object
    additionalProperties: false
    required: [n_values, gap, dt_values, integrators, schemes]
    properties:
      n_values:
        type: array
        minItems: 1
        items: {$ref: "#/$defs/links"}
      gap: {type: number, exclusiveMinimum: 0, maximum: 0.2}
      dt_values:
        type: array
        minItems: 1
        items: {$ref: "#/$defs/time_step"}
      integrators:
        type: array
        minItems: 1
        items: {type: string, enum: [Euler, RK4, implicitfast]}
      schemes:
        type: array
        minItems: 1
        items: {type: string, enum: [moreau, moreau-rigid, rattle]}
  symbolic_numerics:
    type: object
    additionalProperties: false
    required: [mutations_per_formula]
    properties:
      mutations_per_formula:
        type: integer
        minimum: 1
        maximum: 50
        description: typos planted in each derivable formula by the mutation study, 1 to 50
  withdrawal_numerics:
    type: object
    additionalProperties: false
    required: [n_values, n_fixed, dt_fixed, dt_values, withdraw_times, withdraw_time_fixed, cross_withdraw_times,
               stiff_n_values, stiff_cases, record_dt, max_halvings]
    description: the bubble's withdrawal study (replicate.infra.config.withdrawal_sweeps)
    properties:
      n_values: {$ref: "#/$defs/link_counts"}
      n_fixed: {$ref: "#/$defs/links"}
      dt_fixed: {$ref: "#/$defs/time_step"}
      dt_values: {$ref: "#/$defs/time_steps"}
      withdraw_times: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_number"},
                       description: "the blade's withdrawal times, c/g (> 0)"}
      withdraw_time_fixed: {$ref: "#/$defs/positive_number"}
      cross_withdraw_times: {type: boolean, description: "the N series at every withdrawal time, or at the fixed one"}
      stiff_n_values: {type: array, minItems: 2, items: {$ref: "#/$defs/links"},
                       description: "the stiffer chains' N series, at least two (a width's trend in N)"}
      stiff_cases:
        type: array
        minItems: 1
        items:
          type: object
          additionalProperties: false
          required: [bending_stiffness, lock_radius]
          properties:
            bending_stiffness: {type: number, minimum: 0, maximum: 1, description: "B, mu c^4/g, >= 0 (0: none)"}
            lock_radius: {type: number, minimum: 0, maximum: 1,
                          description: "least radius of curvature of a locking chain, c^2/g (0: no lock)"}
      record_dt: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "time between records"}
      max_halvings: {type: integer, minimum: 0, maximum: 10}
  fidelity_preset:
    type: object
    additionalProperties: false
    required: [symbolic, chain, folded_chain, folded_discrete, peers, bubble, lowering_threshold, vibration_sweep,
               peeling, admissibility, bubble_withdrawal, impact, taut_impact]
    properties:
      symbolic: {$ref: "#/$defs/symbolic_numerics"}
      bubble: {$ref: "#/$defs/contact_numerics"}
      bubble_withdrawal: {$ref: "#/$defs/withdrawal_numerics"}
      lowering_threshold: {$ref: "#/$defs/contact_numerics"}
      vibration_sweep:
        type: object
        additionalProperties: false
        required: [n_values, n_fixed, dt_fixed, dt_check, record_dt, max_halvings]
        description: >-
          the taut vibration sweep's runs at (n_fixed, dt_fixed), its pick-up width along n_values (at
          dt_fixed) and at dt_check (at n_fixed, the study point)
        properties:
          n_values: {$ref: "#/$defs/link_counts"}
          n_fixed: {$ref: "#/$defs/links"}
          dt_fixed: {$ref: "#/$defs/time_step"}
          dt_check: {$ref: "#/$defs/time_step"}
          record_dt: {type: number, exclusiveMinimum: 0, maximum: 0.1, description: "time between records"}
          max_halvings: {type: integer, minimum: 0, maximum: 10}
      impact: {$ref: "#/$defs/impact_numerics"}
      taut_impact: {$ref: "#/$defs/contact_numerics"}
      chain: {$ref: "#/$defs/chain_numerics"}
      folded_discrete: {$ref: "#/$defs/folded_discrete_numerics"}
      peers: {$ref: "#/$defs/peers_numerics"}
      folded_chain: {$ref: "#/$defs/folded_chain_numerics"}
      peeling: {$ref: "#/$defs/peeling_numerics"}
      admissibility: {$ref: "#/$defs/admissibility_numerics"}
  angle:
    type: number
    minimum: 0
    maximum: 3.141592653589794
    description: an angle in radians, in [0, pi]
  positive_number:
    type: number
    exclusiveMinimum: 0
    description: a number > 0

properties:
  fidelity:
    type: string
    enum: [draft, ci, publication]
    default: publication
    description: "fidelity preset: draft, ci or publication"
  paper:
    type: string
    minLength: 1
    default: paper/singh-hanna-pickup-and-impact.extract.tex
    description: path of the paper's LaTeX (the project's extract or a full source), relative to the project root
  audit_check_budget_s:
    type: number
    exclusiveMinimum: 0
    maximum: 3600
    default: 60.0
    description: CPU seconds one check of the sympy audit (or of its mutation study) may spend before its record is an error
  folded_chain:
    type: object
    additionalProperties: false
    required: [f_values, length, gravity, mass_per_length]
    properties:
      f_values:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: number
          minimum: 0
          maximum: 1
          description: >-
            dissipation parameter f in [0, 1]: f < 0 injects energy at the fold (violates
            clausius_duhem_final), f > 1 makes the fold tension compressive
      # replicate.continuum.folded_chain.solve's scales lie in [1e-50, 1e50]: every derived unit stays representable
      length: {type: number, minimum: 1.0e-50, maximum: 1.0e+50, description: "chain length l > 0, in [1e-50, 1e50]"}
      gravity: {type: number, minimum: 1.0e-50, maximum: 1.0e+50, description: "gravity |g| > 0, in [1e-50, 1e50]"}
      mass_per_length: {type: number, minimum: 1.0e-50, maximum: 1.0e+50,
                        description: "mass per length mu > 0, in [1e-50, 1e50]"}
  peeling:
    type: object
    additionalProperties: false
    required: [stiffness_values, kinetic_values, pull_angles, gap_angles, stiffness_min, stiffness_max,
               theta_min, beta_max]
    properties:
      stiffness_values:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, description: "stiffness E d/Gamma > 0"}
      kinetic_values:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, description: "kinetic parameter rho_A V^2/Gamma >= 0"}
      pull_angles: {type: array, minItems: 1, items: {$ref: "#/$defs/angle"}}
      gap_angles:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 3.141592653589794, description: "angle in (0, pi]"}
      stiffness_min: {$ref: "#/$defs/positive_number"}
      stiffness_max: {$ref: "#/$defs/positive_number"}
      theta_min:
        type: number
        exclusiveMinimum: 0
        maximum: 0.01
        description: smallest peel angle in (0, 0.01] rad
      beta_max:
        type: number
        minimum: 1
        maximum: 10
        description: largest speed ratio, at least 1 to pass the wave speed
  admissibility:
    type: object
    additionalProperties: false
    required: [diagram_angles, speed_ratio_max, arch_height_min, arch_height_max, arch_speed_min,
               arch_speed_max, a_over_h_min, a_over_h_max, lowering_a_over_h, lowering_speeds]
    properties:
      diagram_angles:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 3.141592653589793,
                description: "free-side angle in (0, pi)"}
      speed_ratio_max: {type: number, exclusiveMinimum: 1, description: "must pass 1, the wave speed"}
      arch_height_min: {$ref: "#/$defs/positive_number"}
      arch_height_max: {type: number, exclusiveMinimum: 0, maximum: 10,
                        description: "apex height over span; taller arches need many collocation nodes"}
      arch_speed_min: {$ref: "#/$defs/positive_number"}
      arch_speed_max: {$ref: "#/$defs/positive_number"}
      lowering_a_over_h:
        type: array
        minItems: 1
        items: {$ref: "#/$defs/positive_number"}
      lowering_speeds:
        type: array
        minItems: 1
        items: {$ref: "#/$defs/positive_number"}
      a_over_h_min: {$ref: "#/$defs/positive_number"}
      a_over_h_max: {$ref: "#/$defs/positive_number"}
  chain:
    type: object
    additionalProperties: false
    required: [mode_amplitude, falling_fraction, swing_angle_deg, lift_speed, pull_speed]
    properties:
      mode_amplitude: {type: number, exclusiveMinimum: 0, maximum: 0.01,
                       description: "small-oscillation amplitude, fraction of L in (0, 0.01]"}
      falling_fraction: {type: number, exclusiveMinimum: 0.1, exclusiveMaximum: 1,
                         description: "fraction of the fall time, in (0.1, 1)"}
      swing_angle_deg: {type: number, minimum: -90, maximum: 90}
      lift_speed: {type: number, exclusiveMinimum: 0, description: "lift speed U > 0"}
      pull_speed: {type: number, exclusiveMinimum: 0, description: "pull speed > 0"}
  bubble:
    type: object
    additionalProperties: false
    required: [scene, withdrawal, thresholds]
    properties:
      withdrawal:
        type: object
        additionalProperties: false
        required: [after, window, band]
        description: replicate.chain_scenes.withdrawal.Withdrawal (it checks the relations between keys)
        properties:
          after: {$ref: "#/$defs/positive_number"}
          window: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}}
          band: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
      scene:
        type: object
        additionalProperties: false
        required: [length, chain_start, back_tension, blade_radius, blade_protrusion, rise_time, t_withdraw,
                   withdraw_time, t_end, window, blade_window, free_window]
        description: replicate.chain_scenes.bubble.BubbleScene, units c = g = mu = 1 (it checks the relations between keys)
        properties:
          length: {$ref: "#/$defs/positive_number"}
          chain_start: {type: number}
          back_tension: {type: number, minimum: 0, exclusiveMaximum: 1, description: "sigma0 / (mu c^2) in [0, 1)"}
          blade_radius: {$ref: "#/$defs/positive_number"}
          blade_protrusion: {$ref: "#/$defs/positive_number"}
          rise_time: {$ref: "#/$defs/positive_number"}
          t_withdraw: {$ref: "#/$defs/positive_number"}
          withdraw_time: {$ref: "#/$defs/positive_number"}
          t_end: {$ref: "#/$defs/positive_number"}
          window: {$ref: "#/$defs/positive_number"}
          blade_window: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}}
          free_window: {type: array, minItems: 2, maxItems: 2, items: {type: number, minimum: 0}}
      thresholds:
        allOf:
          - {$ref: "#/$defs/contact_thresholds"}
          - type: object
            additionalProperties: false
            required: [smooth_deg, kink_deg, smooth_narrowing, falling_ratio, blade_pickup_tolerance_deg,
                       force_rel_tolerance, carried_kink_rel_tolerance, keeps_fraction, law_fraction, smooth_width]
            properties:
              smooth_deg: {}
              kink_deg: {}
              smooth_narrowing: {}
              falling_ratio: {}
              blade_pickup_tolerance_deg: {$ref: "#/$defs/positive_number"}
              force_rel_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
              carried_kink_rel_tolerance: {type: number, exclusiveMinimum: 0, maximum: 1}
              keeps_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, description: "a fraction in (0, 1]"}
              law_fraction: {type: number, exclusiveMinimum: 0, maximum: 1, description: "a fraction in (0, 1]"}
              smooth_width: {$ref: "#/$defs/positive_number"}
  impact:
    type: object
    additionalProperties: false
    required: [thresholds]
    description: the bubble's impact point read record by record (replicate.tasks.impact)
    properties:
      thresholds:
        type: object
        additionalProperties: false
        required: [smooth_fraction, kinked_fraction]
        properties:
          smooth_fraction: {type: number, minimum: 0, exclusiveMaximum: 1,
                            description: "before the withdrawal, at most this fraction of the records kinked: smooth"}
          kinked_fraction: {type: number, exclusiveMinimum: 0, maximum: 1,
                            description: "after it, at least this fraction kinked: kinked"}
  taut_impact:
    type: object
    additionalProperties: false
    required: [scene, tension_ratios, r_fixed, thresholds]
    description: the taut impact (replicate.chain_scenes.taut_impact.Scene checks the relations between keys)
    properties:
      scene:
        type: object
        additionalProperties: false
        required: [angle_deg, airborne, gravity, window, t_end, t_measure]
        properties:
          angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
          airborne: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
          gravity: {type: number, minimum: 0}
          window: {$ref: "#/$defs/positive_number"}
          t_end: {$ref: "#/$defs/positive_number"}
          t_measure: {$ref: "#/$defs/positive_number"}
      tension_ratios:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
        description: sigma- / (mu c^2) in (0, 1), rising
      r_fixed: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
      thresholds:
        type: object
        additionalProperties: false
        required: [kink_deg, slack_tension, taut_kinked_min]
        properties:
          kink_deg: {type: number, exclusiveMinimum: 0, maximum: 90}
          slack_tension: {$ref: "#/$defs/positive_number"}
          taut_kinked_min: {type: number, exclusiveMinimum: 0, maximum: 1}
  lowering_threshold:
    type: object
    additionalProperties: false
    required: [line, measure_height, band, speeds, slow_speed, surge, initial_height, length, ramp_time, thresholds]
    description: the line lowered from rest, its speed ramped (replicate.chain_scenes.lowering_threshold)
    properties:
      line:
        type: object
        additionalProperties: false
        required: [fairlead, window]
        properties:
          fairlead: {type: number, minimum: -1.0e+4, maximum: 1.0e+4, description: "the fairlead's x, a (|x| at most 1e4)"}
          window: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "arclength of the touchdown's window"}
      measure_height: {$ref: "#/$defs/positive_number"}
      band: {type: number, exclusiveMinimum: 0, maximum: 0.5}
      speeds:
        type: array
        minItems: 3
        items: {$ref: "#/$defs/positive_number"}
        description: the grid of lowering speeds, rising; a threshold is read between them
      slow_speed: {$ref: "#/$defs/positive_number"}
      surge:
        type: object
        additionalProperties: false
        required: [kick, duration]
        properties:
          kick: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "the push, a lowering speed in (0, 0.5] sqrt(g a)"}
          duration: {type: number, exclusiveMinimum: 0, maximum: 1000, description: "the run's length, sqrt(a/g)"}
      initial_height: {$ref: "#/$defs/span_axis"}
      length: {$ref: "#/$defs/span_axis"}
      ramp_time: {$ref: "#/$defs/protocol_axis"}
      thresholds:
        type: object
        additionalProperties: false
        required: [reaction_min, slack_tension, kinked_level, lock_level, locked_slack_max]
        properties:
          reaction_min: {$ref: "#/$defs/positive_number", description: "a floor reaction above this is a kink, mu g a"}
          slack_tension: {$ref: "#/$defs/positive_number", description: "sigma- at or below this is slack, mu g a"}
          kinked_level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1, description: "a fraction in (0, 1)"}
          lock_level: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1,
                       description: "the lock onset: the band's criterion first rises through this, in (0, 1)"}
          locked_slack_max: {type: number, minimum: 0, maximum: 1,
                             description: "the locked state is read over bands with at most this share slack, in [0, 1]"}
  vibration:
    type: object
    additionalProperties: false
    required: [sweep]
    properties:
      sweep:
        type: object
        additionalProperties: false
        required: [line, omegas, peak_speeds, control, study, ramp_periods, measure_periods, thresholds]
        description: the taut sweep (replicate.tasks.vibration_sweep); A omega^2 = peak_speed omega < 1 at every point
        properties:
          line: {$ref: "#/$defs/line"}
          omegas: {type: array, minItems: 1, items: {$ref: "#/$defs/positive_number"}}
          peak_speeds: {type: array, minItems: 2, items: {$ref: "#/$defs/positive_number"},
                        description: "the fairlead's A omega, rising"}
          control:
            type: object
            additionalProperties: false
            required: [omega, amplitude]
            description: a forcing with A omega^2 > g
            properties:
              omega: {$ref: "#/$defs/positive_number"}
              amplitude: {$ref: "#/$defs/positive_number"}
          study:
            type: array
            minItems: 1
            description: the sweep points whose pick-up turn width is refined in N and dt
            items:
              type: object
              additionalProperties: false
              required: [omega, peak_speed]
              properties:
                omega: {$ref: "#/$defs/positive_number"}
                peak_speed: {$ref: "#/$defs/positive_number"}
          ramp_periods: {type: number, exclusiveMinimum: 0, maximum: 10}
          measure_periods: {type: number, exclusiveMinimum: 0, maximum: 20}
          thresholds:
            type: object
            additionalProperties: false
            required: [reaction_min, slack_tension, kinked_fraction, turn_angle_deg, width_rel_tol, taut_min]
            properties:
              reaction_min: {$ref: "#/$defs/positive_number", description: "a floor reaction above this counts, mu g a"}
              slack_tension: {$ref: "#/$defs/positive_number", description: "sigma- at or below this is slack, mu g a"}
              kinked_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}
              turn_angle_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90}
              width_rel_tol: {type: number, exclusiveMinimum: 0, maximum: 1}
              taut_min: {type: number, exclusiveMinimum: 0, maximum: 1,
                         description: "a study point's taut share of records for it to decide the pick-up call"}
  refinement:
    type: object
    additionalProperties: false
    required: [order_min, order_max, error_fraction]
    description: when a summary reports a Richardson extrapolate (replicate.numerics.refinement.Gate)
    properties:
      order_min: {type: number, exclusiveMinimum: 0, description: "lowest measured order of an extrapolate, > 0"}
      order_max: {type: number, exclusiveMinimum: 0, description: "highest measured order of an extrapolate"}
      error_fraction:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: "an extrapolate's error estimate must lie below this fraction of its value, in (0, 1]"
  claims:
    type: object
    additionalProperties: false
    required: [folded_chain, peeling, lowering_threshold]
    description: the thresholds that decide the verdicts of the claims (config/claims.yaml), by scene
    properties:
      folded_chain:
        type: object
        additionalProperties: false
        required: [error_max, fall_time_error_max]
        properties:
          error_max: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6, description: "an error bound in (0, 1e-6]"}
          fall_time_error_max: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6, description: "an error bound in (0, 1e-6]"}
      peeling:
        type: object
        additionalProperties: false
        required: [rel_error_max]
        properties:
          rel_error_max: {type: number, exclusiveMinimum: 0, maximum: 1.0e-6, description: "an error bound in (0, 1e-6]"}
      lowering_threshold:
        type: object
        additionalProperties: false
        required: [independence_rel, violation_max, laid_balance_max]
        properties:
          independence_rel: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "a relative tolerance in (0, 0.5]"}
          violation_max: {type: number, minimum: 0, exclusiveMaximum: 1, description: "a fraction in [0, 1)"}
          laid_balance_max: {type: number, exclusiveMinimum: 0, maximum: 0.5, description: "a relative tolerance in (0, 0.5]"}
  fidelities:
    type: object
    additionalProperties: false
    required: [draft, ci, publication]
    properties:
      draft: {$ref: "#/$defs/fidelity_preset"}
      ci: {$ref: "#/$defs/fidelity_preset"}
      publication: {$ref: "#/$defs/fidelity_preset"}
