# What the replication must show, checked by `replicate check` in CI (see replicate.reporting.status).
# headlines: values read from results/ (a source in the syntax of replicate.infra.sources: file#path.to.key,
#   file.csv#column[f=0.5], file.csv#max(column)) and compared with an exact value where one exists, else with
#   a bound.  tolerance: {rel: x} relative, {abs: x} absolute, {min: a, max: b} a range (both sides
#   always: an error below zero or a sign flip must not pass), omitted: exact equality.
#   A tolerance that switches a headline off is refused: a bound that is not finite, rel of 1 or
#   more, abs as wide as the value, a range that does not hold the expected value.
#   A quantity whose threshold decides a claim's verdict is not a headline: its threshold is one key
#   of config/config.yaml (`claims:`, or a scene's `thresholds:`), shown in the claim's entry.
# claims: the lowest acceptable verdict of each claim of config/claims.yaml (not reproduced < partly
#   < reproduced).  A claim that falls below it fails CI; one that rises is reported as it is.
# The expectations describe results at fidelity ci and publication: `replicate check` refuses (exit 2)
#   a status page made at draft, whose coarse chains are not expected to meet them.
headlines:
- id: audit-equations-covered
  source: symbolic/audit.json#summary.equations_covered
  expected: 53
- id: audit-fails
  source: symbolic/audit.json#summary.fails
  expected: [prose:impact_speed_in_kink_criterion, prose:steady_catenary_tension]
- id: fall-time-f0
  description: Calkin & March fall time, sqrt(l/(4g)) B(3/4, 1/2)
  source: folded_chain/summary.csv#fall_time[f=0.0]
  expected: 1.19814023473559220744
  tolerance: {rel: 1.0e-10}
- id: fall-time-f0.5
  source: folded_chain/summary.csv#fall_time[f=0.5]
  expected: 1.2935547796148952
  tolerance: {rel: 1.0e-10}
- id: fall-time-f1
  description: free fall, sqrt(2 l/g)
  source: folded_chain/summary.csv#fall_time[f=1.0]
  expected: 1.41421356237309504880
  tolerance: {rel: 1.0e-10}
- id: fall-time-quadrature-check-max
  source: folded_chain/summary.csv#max(fall_time_quadrature_rel_error)
  expected: 0.0
  tolerance: {min: 0.0, max: 1.0e-12}
- id: history-error-max
  description: every output of every f against quadrature of dt = dy/u, an independent route (measured 7e-14)
  source: folded_chain/summary.csv#max(history_error)
  expected: 0.0
  tolerance: {min: 0.0, max: 1.0e-12}
- id: ode-history-error-max
  description: the regularized ODE route's history against the same quadrature (measured 2e-12)
  source: folded_chain/summary.csv#max(ode_history_error)
  expected: 0.0
  tolerance: {min: 0.0, max: 1.0e-10}
- id: speed-exponent-f0
  description: >-
    tip speed ~ (l - x)^((f - 1)/2) at the end of the fall, fitted over y < 1e-4 l; the next term of
    u(y) biases the local slope by -4 y^2/(1 - 4 y^2), at most 4e-8 there (measured 1.8e-10)
  source: folded_chain/summary.csv#speed_exponent[f=0.0]
  expected: -0.5
  tolerance: {abs: 4.0e-8}
- id: peeling-small-angle-coefficient
  source: peeling/checks.json#small_angle_coefficient
  expected: 2.0
  tolerance: {rel: 1.0e-12}
- id: peeling-kendall-tends-to-rivlin
  source: peeling/checks.json#kendall_tends_to_rivlin
  expected: true
- id: admissibility-impact-fraction
  source: admissibility/checks.json#kink_map.impact.admissible_fraction_where_reaction
  expected: 1.0
- id: admissibility-pickup-admissible-points
  source: admissibility/checks.json#kink_map.pickup.admissible_points
  expected: 0
- id: catenary-criterion-holds
  source: admissibility/checks.json#catenary.criterion_holds_everywhere
  expected: true
- id: catenary-bvp-against-closed-form
  description: >-
    the criterion ratio on the solved arches against the closed form, over the solve_bvp tolerance
    (measured 1.2 at draft, 0.55 at ci, 0.08 at publication)
  source: admissibility/checks.json#catenary.closed_form_ratio_error_over_tol
  expected: 0.0
  tolerance: {min: 0.0, max: 10.0}
- id: lowering-criterion-can-fail
  description: some configured quasi-static lowering touches down smoothly (criterion computed, speeds fixed in the config)
  source: admissibility/checks.json#lowering.criterion_can_fail
  expected: true
- id: lowering-closed-form-against-geometry
  source: admissibility/checks.json#lowering.closed_form_vs_geometry_rel_error_max
  expected: 0.0
  tolerance: {min: 0.0, max: 1.0e-8}
- id: lowering-critical-speed-a-over-h-1
  description: sqrt(3)/2, the critical lowering speed at a/h = 1
  source: admissibility/checks.json#lowering.critical_speed_at_a_over_h_1
  expected: 0.8660254037844386
  tolerance: {rel: 1.0e-12}
- id: lowering-smooth-touchdown-balance
  description: >-
    kappa (sigma- - mu s0'^2) / mu g at the lowered line's touchdown below the lock, median over the lines: 1 at
    any smooth touchdown (replicate.chain_scenes.lowering_threshold.smooth_touchdown_balance; measured 0.98 at ci and at publication)
  source: lowering/threshold_summary.json#balance.smooth.median
  expected: 1.0
  tolerance: {abs: 0.2}
- id: lowering-locked-touchdown-is-not-smooth
  description: >-
    the same balance over the bands from the lock onset up, median over the lines: sigma- near mu s0'^2 at a
    curvature of order one, so far below 1 (measured 0.06 at ci, 0.09 at publication); the balance's control
  source: lowering/threshold_summary.json#balance.locked.median
  expected: 0.0
  tolerance: {min: -0.5, max: 0.5}
- id: lowering-laid-part-balance
  description: >-
    |(H + mu s0 x0'')/sigma- - 1| below the lock, median over the bands of every line: sigma- read from the floor
    end's motion as the laid part's balance (replicate.chain_scenes.lowering_threshold.laid_part_tension) against
    sigma- from the links' impulses (measured 0.0023 at ci)
  source: lowering/threshold_summary.json#laid_part.smooth.laid.error.p50
  expected: 0.0
  tolerance: {min: 0.0, max: 0.02}
- id: lowering-laid-part-massless
  description: >-
    the same with a massless laid part, |H/sigma- - 1| (the quasi-static estimate's sigma- = H), over the same
    bands: the balance's control, far from 0 (measured 0.48 at ci)
  source: lowering/threshold_summary.json#laid_part.smooth.massless.error.p50
  expected: 0.5
  tolerance: {min: 0.1, max: 5.0}
- id: chain-hanging-order-in-n
  description: discrete mode frequencies converge to the Bessel values at second order in 1/N
  source: chain_validation/summary.json#hanging.order_in_n.1
  expected: -2.0
  tolerance: {abs: 0.1}
- id: chain-hanging-order-in-dt-rattle
  source: chain_validation/summary.json#hanging.order_in_dt.rattle
  expected: 2.0
  tolerance: {abs: 0.2}
- id: chain-falling-force-ratio
  description: >-
    floor force over landed weight, Richardson-extrapolated in N from the three finest chains
    (order measured, not assumed), tends to 3 (measured 3 + 5e-6 with an estimated error 2e-5 at ci)
  source: chain_validation/summary.json#falling.force_ratio_extrapolated
  expected: 3.0
  tolerance: {abs: 1.0e-4}
- id: chain-falling-order-in-n
  source: chain_validation/summary.json#falling.order_in_n
  expected: -1.0
  tolerance: {abs: 0.1}
- id: chain-rattle-energy-drift
  source: chain_validation/summary.json#energy.drift
  expected: 0.0
  tolerance: {min: 0.0, max: 1.0e-8}
- id: chain-heap-order-in-n
  source: chain_validation/summary.json#driven.order_in_n
  expected: -1.0
  tolerance: {abs: 0.1}
- id: chain-worst-length-error
  source: chain_validation/summary.json#worst_length_error
  expected: 0.0
  tolerance: {min: 0.0, max: 1.0e-12}
- id: chain-pickup-rattle-order
  description: >-
    RATTLE with the floor's active set (rigid links, a drive and a floor) on a smooth pick-up: the
    least-squares order in dt of the free end's position (measured 1.88 at ci; the local orders scatter
    as the floor's nodes are released between steps)
  source: chain_validation/summary.json#pickup.order_fit.rattle
  expected: 2.0
  tolerance: {abs: 0.3}
- id: chain-pickup-moreau-order
  description: Moreau-Jean on the same pick-up, first order (measured 0.76 at ci)
  source: chain_validation/summary.json#pickup.order_fit.moreau
  expected: 1.0
  tolerance: {abs: 0.35}
- id: chain-pickup-rattle-energy-order
  description: >-
    RATTLE with the floor's active set, a chain picked up by a constant end force (half its weight):
    the order in dt of the largest error in KE + PE - F dy, which is exactly conserved (measured 2.01 at ci)
  source: chain_validation/summary.json#pickup.energy_order_fit.rattle
  expected: 2.0
  tolerance: {abs: 0.2}
- id: chain-pickup-rattle-energy-error
  description: >-
    the same, at the finest dt, over M g L (measured 9.0e-7 at ci, dt = 1/2048; 2.3e-7 at publication,
    dt = 1/4096), while Moreau-Jean dissipates 6.3e-3 and 3.4e-3 there
  source: chain_validation/summary.json#pickup.rattle_finest_energy_error
  expected: 0.0
  tolerance: {min: 0.0, max: 5.0e-5}
- id: chain-pickup-schemes-agree
  description: >-
    the free end's position from RATTLE and from Moreau-Jean at their finest dt, two schemes apart
    (measured 2.6e-5 L, within Moreau's own error there)
  source: chain_validation/summary.json#pickup.rattle_vs_moreau
  expected: 0.0
  tolerance: {min: 0.0, max: 2.0e-4}
- id: folded-discrete-rattle-f-effective
  description: >-
    the conservative discrete folded chain (RATTLE, finest N and dt, gap 1 % L) against the continuum
    f-family of appendix B: its effective f tends to 0, the energy-conserving continuum (measured 0.006
    at N = 400, falling like N^-2)
  source: folded_discrete/summary.json#finest.rattle.f_effective
  expected: 0.0
  tolerance: {min: 0.0, max: 0.02}
- id: folded-discrete-rattle-support-force
  description: >-
    the support force of the conservative discrete folded chain (finest RATTLE run) against the
    energy-conserving continuum's (1 + f) u^2 + s0 at f = 0, worst over tip drops 0.25, 0.5, 0.75 L
    (measured 1.1 % at N = 400)
  source: folded_discrete/summary.json#finest.rattle.support_rel_diff_f0
  expected: 0.0
  tolerance: {min: 0.0, max: 0.05}
- id: peers-agreement
  description: >-
    t(0.9 L) of the folded chain from MuJoCo's RK4 (hinge joints) against this engine's RATTLE (node
    coordinates), same chain, at MuJoCo's finest dt: an independent engine, within the benchmark's own
    accuracy target of 1e-4 (measured 3.3e-6 at N = 100, dt 2e-4; 5.2e-5 at N = 400, dt 6e-4, where RK4's own error
    falls at order 4.3 from dt 8e-4)
  source: benchmarks/peers.json#mujoco_rk4_vs_rattle_rel_diff
  expected: 0.0
  tolerance: {min: 0.0, max: 1.0e-4}
- id: peers-peak-memory
  description: >-
    the peak memory of the MuJoCo benchmark's job (MB, resident, summed over the processes that ran at once),
    within the workflow's limit of 500 MB a job (measured 364 MB at ci and 420 at publication with 2 cores;
    521 and 535 when every worker loaded both engines)
  source: benchmarks/peers.json#peak_rss_mb
  expected: 500.0
  tolerance: {min: 0.0, max: 500.0}
- id: bubble-blade-pickup-angle
  description: >-
    the pick-up point's tangent jump while the blade holds the chain, finest N, against the angle of the
    blade's flank acos(1 - b/r) where the chain meets it (measured 31.3 deg at ci, N = 1800; 35.3 at N = 3600)
  source: bubble/summary.json#phases.blade.pickup_jump_deg.finest
  expected: 36.86989764584401
  tolerance: {abs: 7.0}
- id: bubble-free-impact-jump
  description: the impact point's tangent jump after the blade withdraws, finest N (a kink; measured 63 deg at ci)
  source: bubble/summary.json#phases.free.impact_jump_deg.finest
  expected: 60.0
  tolerance: {min: 40.0, max: 85.0}
- id: bubble-free-pickup-wave-speed-ratio
  description: >-
    after the blade withdraws, the pick-up point's material speed over the transverse wave speed sqrt(sigma-/mu)
    (measured 0.92 at ci, 0.95 at N = 3600: tending to 1)
  source: bubble/summary.json#free_pickup_wave_speed_ratio
  expected: 1.0
  tolerance: {abs: 0.15}
- id: vibration-pickup-width
  description: >-
    the taut sweep's pick-up turn width (to 10 deg) at its finest N, converged in N (measured 0.139 a at ci,
    0.138 a at publication; a smooth catenary of parameter a reads about 0.17 a)
  source: vibration/sweep.json#pickup_width.finest
  expected: 0.139
  tolerance: {abs: 0.01}
- id: vibration-sweep-taut-min
  description: >-
    the lowest taut fraction of the records over the taut sweep's runs, all with A omega^2 < g
    (measured 0.56 at ci and publication): the bottom goes slack below A omega^2 = g
  source: vibration/sweep.json#taut_fraction_min
  expected: 0.56
  tolerance: {abs: 0.05}
claims:
  jump-conditions: reproduced
  invariant-energy: reproduced
  compatibility: reproduced
  conserving: reproduced
  kinematics: partly               # prose:impact_speed_in_kink_criterion fails as printed
  asymmetry: reproduced
  admissibility-maps: reproduced
  catenary: partly                 # prose:steady_catenary_tension fails as printed
  kink-criterion: reproduced
  kink-criterion-arches: reproduced
  clausius-duhem: reproduced
  folded-chain-virga: reproduced
  calkin-march: reproduced
  free-fall: reproduced
  fall-time: reproduced
  energy-balance: reproduced
  rivlin-kendall: reproduced
  peeling-numerics: reproduced
  pile-kinematics: reproduced
  bubble-blade-pickup: reproduced
  bubble-free-pickup: not reproduced   # the ideal chain keeps a kink after quick withdrawals, its width set by the links (a slow one leaves a ramp: partly at publication)
  bubble-free-pickup-stiff: partly     # bending or a lock spreads the turn over a width that does not narrow in N (reproduced at ci and publication)
  bubble-impact: partly           # read record by record: kinked on at most 0.32 of the blade phase's records, 0.97-1 after it (reproduced at ci and publication)
  impact-force: partly            # the momentum flux term is reproduced; the tension term is not tested: a kinked record of the taut impact is slack
  lowering-threshold: partly       # from rest: reactions follow the criterion record by record; the lock onset moves with h0 and L
  vibrated-touchdown: partly       # the taut sweep: the pick-up width converges in N; no taut laying kinks, the bottom goes slack first
