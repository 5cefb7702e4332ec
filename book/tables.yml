# The book's tables: each a results file (json + path to a list or a mapping, or csv), optional
# filters (where, startswith), and its columns (field, header, format, style: code | math | bold,
# scale, default for an empty cell, fallback to another field, join for a list).
audit_table:
  json: symbolic/audit.json
  path:
  - records
  columns:
  - &id001
    header: eq.
    field: number
    default: prose
  - &id002
    header: label
    field: label
    style: code
  - &id003
    header: verdict
    field: verdict
    style: bold
  - header: equation / statement
    field: latex
    style: math
    fallback: statement
  - header: kind
    field: kind
  - header: residual
    field: residual
    style: code
  - &id004
    header: conditions
    field: conditions
    default: "\u2013"
  - header: derived from
    field: derived_from
    join: code
  widths:
  - 5
  - 14
  - 8
  - 30
  - 8
  - 10
  - 15
  - 10
audit_governing:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: governing
  columns: &id005
  - *id001
  - *id002
  - *id003
  - header: equation
    field: latex
    style: math
    fallback: statement
  - *id004
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_invariance:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: invariance
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_compatibility:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: compatibility
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_conserving:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: conserving
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_admissibility:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: admissibility
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_clausius_duhem:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: clausius_duhem
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_falling:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: falling
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_peel:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: peel
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_heap:
  json: symbolic/audit.json
  path:
  - records
  where:
    section: heap
  columns: *id005
  widths:
  - 5
  - 20
  - 10
  - 45
  - 20
  empty: No displayed equations.
audit_fails:
  json: symbolic/audit.json
  path:
  - records
  where:
    verdict: fails
  empty: Every relation holds as printed.
  columns:
  - header: label
    field: label
    style: code
  - header: statement
    field: statement
  - header: residual
    field: residual
    style: code
  - header: holds when
    field: conditions
  widths:
  - 20
  - 35
  - 20
  - 25
audit_mutations_operators:
  json: symbolic/mutations.json
  path:
  - per_operator
  columns:
  - header: operator
    field: key
    style: code
  - header: mutants
    field: n
  - header: killed
    field: killed
  widths:
  - 40
  - 30
  - 30
audit_mutations_families:
  json: symbolic/mutations.json
  path:
  - per_family
  columns:
  - header: family
    field: key
    style: code
  - header: mutants
    field: n
  - header: killed
    field: killed
  - header: kill rate
    field: kill_rate
    scale: 100
    format: .0f
  widths:
  - 40
  - 20
  - 20
  - 20
audit_definitions_read:
  json: symbolic/audit.json
  path:
  - records
  where:
    verdict: definition
  columns:
  - header: label
    field: label
    style: code
  - header: formula
    field: latex
    style: math
  - header: how it is read
    field: method
  - header: not checked
    field: unchecked
    default: "\u2013"
  widths:
  - 20
  - 35
  - 25
  - 20
audit_mutations_survivors:
  json: symbolic/mutations.json
  path:
  - survivors
  empty: No mutant survived.
  columns:
  - header: formula
    field: formula
    style: code
  - header: operator
    field: operator
    style: code
  - header: mutant
    field: mutant
    style: math
  widths:
  - 25
  - 15
  - 60
status_claims:
  source: status/status.json#claims
  class: status-claims
  widths:
  - 4
  - 15
  - 45
  - 20
  - 16
  columns:
  - header: §
    field: section
  - header: verdict
    field: verdict_shown
    style: bold
  - header: claim of the paper
    field: claim
  - header: paper
    field: paper
  - header: negative control
    field: control_summary
status_freshness:
  source: status/status.json#freshness
  empty: None.
  widths:
  - 30
  - 12
  - 25
  - 33
  columns:
  - header: file
    field: file
    style: code
  - header: problem
    field: problem
  - header: input
    field: input
    style: code
    default: "–"
  - header: how to remake it
    field: remedy
status_headlines:
  json: status/status.json
  path:
  - headlines
  widths:
  - 25
  - 25
  - 25
  - 15
  - 10
  columns:
  - header: headline
    field: id
    style: code
  - header: value
    field: value
    style: code
  - header: expected
    field: expected
    style: code
  - header: tolerance
    field: tolerance
    style: code
    default: exact
  - header: ok
    field: ok
folded_summary:
  csv: folded_chain/summary.csv
  columns:
  - header: f
    field: f
    format: g
  - header: fall time / sqrt(l/g)
    field: fall_time
    format: .12f
  - header: exact (mpmath)
    field: fall_time_exact
  - header: rel. error
    field: fall_time_rel_error
    format: .1e
  - header: / free fall
    field: fall_time_freefall_ratio
    format: .10f
  - header: history error (quadrature of dt = dy/u)
    field: history_error
    format: .1e
  - header: ODE fall-time error
    field: ode_fall_time_rel_error
    format: .1e
  - header: ODE history error
    field: ode_history_error
    format: .1e
  - header: Calkin-March error
    field: calkin_march_error
    format: .1e
    default: "\u2013"
  - header: free-fall error
    field: free_fall_error
    format: .1e
    default: "\u2013"
  - header: energy residual
    field: energy_residual_max
    format: .1e
  - header: budget residual
    field: energy_budget_residual_max
    format: .1e
  - header: speed exponent
    field: speed_exponent
    format: .10f
  - header: exact
    field: speed_exponent_exact
    format: g
  - header: wall time (ms)
    field: wall_time_s
    scale: 1000
    format: .2f
  - header: outputs
    field: n_output
    format: .0f
folded_choice:
  json: folded_chain/pareto_choice.json
  path:
  - choices
  columns:
  - header: fidelity
    field: fidelity
  - header: tolerance
    field: tolerance
    format: g
  - header: cheapest route meeting it
    field: route
    style: code
  - header: its worst error
    field: error
    format: .1e
    default: "\u2013"
  - header: wall time (ms)
    field: wall_time_ms
    format: .2f
    default: "\u2013"
folded_benchmark:
  json: benchmarks/folded_chain.json
  path:
  - figures
  columns:
  - header: f
    field: f
    format: g
  - header: outputs
    field: n_output
  - header: best (ms)
    field: best_s
    scale: 1000
    format: .2f
  - header: median (ms)
    field: median_s
    scale: 1000
    format: .2f
  - header: history error
    field: history_error
    format: .1e
peeling_extremes:
  json: peeling/checks.json
  path:
  - extremes
  columns:
  - header: theta (rad)
    field: theta
    format: .3g
  - header: E d/Gamma
    field: stiffness
    format: g
    default: inf (inextensible)
  - header: F/(b Gamma)
    field: force
    format: .17g
  - header: mpmath reference
    field: reference
  - header: rel. error
    field: rel_error
    format: .1e
peeling_gap_check:
  json: peeling/checks.json
  path:
  - gap_against_mpmath
  columns:
  - header: theta (rad)
    field: theta
    format: .3g
  - header: E d/Gamma
    field: stiffness
    format: g
  - header: gap
    field: gap
    format: .6e
  - header: rel. error vs mpmath
    field: rel_error
    format: .1e
peeling_angles:
  json: peeling/checks.json
  path:
  - angle_as_adhesion_vanishes
  columns:
  - header: phi = F/(b Gamma)
    field: force_over_adhesion
    format: g
  - header: theta
    field: theta
    format: .6g
  - header: sqrt(2/phi)
    field: sqrt_2_over_phi
    format: .6g
peeling_audit:
  json: peeling/checks.json
  path:
  - audit_verdicts
  columns:
  - header: record
    field: key
    style: code
  - header: verdict
    field: value
    style: bold
adm_kinematics:
  json: admissibility/checks.json
  path:
  - kinematics
  columns:
  - header: kind
    field: key
  - header: random states
    field: samples
  - header: velocity_compatibility residual
    field: velocity_compatibility_max
    format: .1e
  - header: velocity_constraint residual
    field: velocity_constraint_max
    format: .1e
  - header: shock_speed residual
    field: shock_speed_max
    format: .1e
adm_map:
  json: admissibility/checks.json
  path:
  - kink_map
  columns:
  - header: kind
    field: key
  - header: grid points
    field: points
  - header: admissible fraction where p > 0
    field: admissible_fraction_where_reaction
    format: .3f
  - header: admissible points
    field: admissible_points
  - header: reaction iff |s0'| > sqrt(sigma_f/mu)
    field: reaction_iff_supersonic
  - header: E two ways, largest difference
    field: E_two_ways_max_difference
    format: .1e
  - header: min [[sigma]] where admissible
    field: jump_sigma_min_where_admissible
    format: .2e
    default: no admissible point
adm_lowering:
  json: admissibility/checks.json
  path:
  - lowering
  - examples
  columns:
  - header: a/h
    field: a_over_h
    format: g
  - header: lowering speed / sqrt(g h)
    field: speed
    format: g
  - header: touchdown speed |s0'|
    field: touchdown_speed
    format: .4f
  - header: sqrt(H/mu)
    field: wave_speed
    format: .4f
  - header: kink
    field: kink
chain_cost:
  json: benchmarks/chain.json
  path:
  - rows
  columns:
  - header: links N
    field: n_links
  - header: floor
    field: floor
  - header: steps
    field: steps
  - header: us per step
    field: s_per_step
    scale: 1000000.0
    format: .2f
  - header: ns per link-step
    field: ns_per_link_step
    format: .1f
folded_discrete_fall:
  csv: folded_discrete/fall.csv
  widths:
  - 12
  - 6
  - 8
  - 8
  - 14
  - 12
  - 12
  - 10
  - 18
  columns:
  - header: scheme
    field: scheme
  - header: N
    field: N
    format: .0f
  - header: gap / L
    field: gap
    format: g
  - header: dt
    field: dt
    format: g
  - header: t(0.9 L) / free fall
    field: t09_over_freefall
    format: .5f
    default: not reached
  - header: effective f
    field: f_effective
    format: .4f
    default: outside [0, 1]
  - header: energy lost at 0.9 L
    field: energy_lost_at_09
    format: .1e
    default: "\u2013"
  - header: pieces substepped
    field: substepped_pieces
    format: .0f
  - header: run
    field: message
peers:
  csv: benchmarks/peers.csv
  widths:
  - 12
  - 10
  - 6
  - 8
  - 10
  - 12
  - 14
  - 12
  - 16
  columns:
  - header: engine
    field: engine
  - header: scheme
    field: scheme
  - header: N
    field: N
    format: .0f
  - header: dt
    field: dt
    format: g
  - header: us per step
    field: us_per_step
    format: .1f
  - header: wall time to t(0.9 L) (s)
    field: cost_to_t09_s
    format: .3f
    default: "\u2013"
  - header: t(0.9 L) / free fall
    field: t09_over_freefall
    format: .7f
    default: not reached
  - header: relative error
    field: rel_error
    format: .1e
    default: "\u2013"
  - header: energy drift
    field: energy_drift
    format: .1e
    default: "\u2013"
bubble_kinks:
  csv: bubble/kinks.csv
  columns:
  - header: N
    field: N
    format: .0f
  - header: dt
    field: dt
    format: g
  - header: phase
    field: phase
  - header: pick-up jump (deg)
    field: pickup_jump_deg
    format: .1f
  - header: impact jump (deg)
    field: impact_jump_deg
    format: .1f
  - header: impact P.N / predicted
    field: impact_force_over_predicted
    format: .2f
    default: "\u2013"
  - header: pick-up speed / wave speed
    field: pickup_criterion
    format: .3f
    default: slack
  - header: wall time (s)
    field: wall_time_s
    format: .1f
lowering_threshold:
  csv: lowering/threshold.csv
  columns:
  - header: "h0"
    field: initial_height
    format: g
  - header: "L"
    field: length
    format: g
  - header: "ramp time"
    field: ramp_time
    format: g
  - header: "N"
    field: N
    format: .0f
  - header: "dt"
    field: dt
    format: g
  - header: "kinks (V)"
    field: threshold
    format: .3f
    default: "none"
  - header: "largest share kinked"
    field: kinked_fraction_max
    format: .2f
    default: "–"
  - header: "criterion (V)"
    field: criterion_threshold
    format: .3f
    default: "none"
  - header: "slack (V)"
    field: slack_threshold
    format: .3f
    default: "none"
  - header: "lock onset (V)"
    field: lock_onset
    format: .3f
    default: "none"
  - header: "criterion, locked"
    field: criterion_locked
    format: .3f
    default: "–"
  - header: "balance below the lock"
    field: balance_smooth
    format: .2f
    default: "–"
  - header: "balance from the lock"
    field: balance_locked
    format: .2f
    default: "–"
  - header: "sigma- (median)"
    field: sigma_median
    format: .2f
    default: "–"
  - header: "surge period at a/h = 1"
    field: surge_period_at_measuring_height
    format: .1f
  - header: "noise floor"
    field: noise_floor
    format: .4f
    default: "–"
  - header: "wall time (s)"
    field: wall_time_s
    format: .1f
folded_discrete_cheapest:
  json: folded_discrete/summary.json
  path:
  - cheapest_within
  columns:
  - header: tolerance on t(0.9 L)
    field: tolerance
    format: g
  - header: cheapest release
    field: scheme
    default: none of the runs
  - header: N
    field: N
    format: .0f
    default: –
  - header: gap (L)
    field: gap
    format: g
    default: –
  - header: dt
    field: dt
    format: g
    default: –
  - header: error
    field: error
    format: .1e
    default: –
  - header: wall time (s)
    field: wall_time_s
    format: .3f
    default: –
folded_discrete_gap:
  csv: folded_discrete/gap_offsets.csv
  columns:
  - header: gap / L
    field: gap
    format: g
  - header: offset, N -> infinity
    field: offset_extrapolated
    format: .3e
    default: no asymptotic order
  - header: its error
    field: offset_error
    format: .1e
    default: –
  - header: order in N
    field: order_in_n
    format: .2f
    default: –
  - header: finest N
    field: n_finest
    format: .0f
  - header: offset at the finest N
    field: offset_finest
    format: .3e
  - header: in the fit
    field: in_fit
  - header: release transient (estimate)
    field: predicted_offset
    format: .2e
vibration_pickup_widths:
  json: vibration/sweep.json
  path:
  - pickup_widths
  columns:
  - header: omega
    field: omega
    format: g
  - header: A omega
    field: peak_speed
    format: g
  - header: taut fraction
    field: taut_fraction
    format: .2f
  - header: decides the call (taut)
    field: taut
  - header: turn width by N (a)
    field: width
    format: .4f
  - header: N
    field: N
  - header: change in dt (a)
    field: change_in_dt
    format: .1e
  - header: error estimate (a)
    field: error_estimate
    format: .1e
  - header: links at finest N
    field: finest_in_links
    format: .1f
  - header: call
    field: call
    style: bold
vibration_study_cost:
  csv: vibration/sweep.csv
  where:
    role: study
  columns:
  - header: omega
    field: omega
    format: g
  - header: A omega
    field: peak_speed
    format: g
  - header: N
    field: N
    format: .0f
  - header: dt
    field: dt
    format: g
  - header: pick-up turn width (a)
    field: pickup_turn_width
    format: .4f
    default: "–"
  - header: wall time (s)
    field: wall_time_s
    format: .2f
