# Configuration of the replication workflow.  Every physical and numerical parameter lives here;
# the file is validated against workflow/schemas/config.schema.yaml before any job runs.
# Pick a fidelity preset with:  snakemake --cores 2 --config fidelity=draft|ci|publication

fidelity: publication

# The paper's LaTeX, relative to the project root: the project's extract (equations, structure
# and the inline formulas the audit checks), or a full source; both give the same audit.
paper: paper/singh-hanna-pickup-and-impact.extract.tex
# CPU seconds one audit check may spend before its record is an error (the slowest takes about 1 s;
# sympy's simplify follows Python's hash seed, and under an unlucky seed could run for minutes)
audit_check_budget_s: 60.0

# Physical parameters, by scene.  Results are nondimensional (units of l, g, mu); these set the
# dimensional scale of the histories written to results/.
folded_chain:
  f_values: [0.0, 0.25, 0.5, 0.75, 1.0]   # dissipation parameter f of jump_prescription, in [0, 1]
  length: 1.0                              # chain length l (m)
  gravity: 1.0                             # |g| (m/s^2)
  mass_per_length: 1.0                     # mu (kg/m)

peeling:
  stiffness_values: [10.0, 100.0, 1000.0, 10000.0]   # lambda = E d / Gamma for Kendall's elastic law
  kinetic_values: [0.0, 1.0, 10.0]               # m = rho_A V^2 / Gamma, tape inertia at given Gamma
  pull_angles: [0.5, 1.5707963267948966, 3.141592653589793]  # theta (rad) for the wave-speed limit
  gap_angles: [0.1, 0.5, 1.5707963267948966, 3.141592653589793]  # theta (rad) of the Kendall-Rivlin gap
  stiffness_min: 1.0                             # range of lambda for the gap
  stiffness_max: 1.0e+12
  theta_min: 1.0e-8                              # smallest peel angle of the force curves (rad)
  beta_max: 1.5                                  # peel speed / wave speed, passing 1

admissibility:
  diagram_angles: [0.3490658503988659, 0.7853981633974483, 1.5707963267948966, 2.356194490192345]
  speed_ratio_max: 2.0          # |s0'| / sqrt(sigma_free/mu) on the kink map
  arch_height_min: 0.01         # apex height of the steady arches, in units of their span w
  arch_height_max: 3.0
  arch_speed_min: 0.3           # flow speed of the steady arches, sqrt(g w); slow ones carry no string arch
  arch_speed_max: 30.0
  a_over_h_min: 0.01            # catenary parameter over fairlead height, lowering example
  a_over_h_max: 100.0
  lowering_a_over_h: [0.1, 1.0, 10.0]          # lowering examples: a/h of the line ...
  lowering_speeds: [0.1, 0.3, 0.6, 1.0, 2.0]   # ... and lowering speeds, sqrt(g h)

chain:                         # the discrete chain's validation scenes (units L, g, mu)
  mode_amplitude: 1.0e-4       # amplitude of the hanging-chain mode, fraction of L
  falling_fraction: 0.8        # the falling chain is followed until about this fraction of its fall time
  swing_angle_deg: -30.0       # initial angle of the swinging chain (RATTLE energy test)
  lift_speed: 1.0              # speed U at which the heap is lifted, sqrt(g L)
  pull_speed: 2.0              # speed of the chain pulled along the floor, sqrt(g L)

bubble:                        # the chain bubble of Fig. 5 (units c = g = mu = 1: lengths c^2/g, times c/g)
  scene:
    length: 4.5                # chain length
    chain_start: -1.0          # x of the pulled (left) end at t = 0; the blade is at x = 0
    back_tension: 0.5          # sigma0 holding back the trailing end, mu c^2 (an arch needs < 1)
    blade_radius: 0.02         # the blade tip, a disc (at least L/N: contact is with the nodes)
    blade_protrusion: 0.004    # b, the tip above the floor: the chain leaves it at acos(1 - b/r)
    rise_time: 0.1
    t_withdraw: 1.5
    withdraw_time: 0.05
    t_end: 2.3
    window: 0.02               # arclength over which a contact's tangent jump is read
    blade_window: [1.2, 1.5]   # times averaged for the blade phase ...
    free_window: [1.75, 2.05]  # ... and for the free phase, after the blade has gone
  withdrawal:                  # the free pick-up after withdrawals of several durations (results/bubble/withdrawal.csv)
    after: 0.45                # each run ends this long after the blade has gone (c/g)
    window: [0.1, 0.4]         # times after the blade has gone over which each run's turn is summarised
    band: [0.06, 0.14]         # arclength beyond the pick-up over which its plateau line is fitted (c^2/g)
  thresholds:
    smooth_deg: 5.0            # a contact reading below this at the finest N is smooth
    kink_deg: 15.0             # above this, and not falling as N doubles, kinked
    smooth_narrowing: 0.25     # below kink_deg, a bend narrowing at a lower order in N (a kink's is 1): smooth
    blade_pickup_tolerance_deg: 3.0   # the preset's tolerance on the blade-phase pick-up angle
    force_rel_tolerance: 0.3   # impact force against -(sigma- - mu s0'^2) sin(theta)
    carried_kink_rel_tolerance: 0.15  # free pick-up: jump over the blade's, and speed over the wave speed, near 1
    falling_ratio: 0.8         # a jump reading below this fraction of the previous N's is falling: not a kink
    keeps_fraction: 0.5        # free pick-up: the contact's acceleration keeps the kink if the transport law's
                               # change of its angle is below this part of gravity's alone
    law_fraction: 0.25         # the transport law accounts for the kept angle if it misses by less than this part
    smooth_width: 0.03         # withdrawal: a pick-up turn wider than this (c^2/g) reads as smooth on a record

impact:                        # the bubble's impact point read record by record (a record kinked: its jump above
  thresholds:                  # bubble.thresholds.kink_deg); smooth before the withdrawal, kinked after it
    smooth_fraction: 0.25      # before: at most this fraction of the records kinked, and not rising with N
    kinked_fraction: 0.9       # after: at least this fraction kinked

taut_impact:                   # a chain laid onto the floor by a drive, its airborne side held under tension by a
  scene:                       # load on the floor end (replicate.chain_scenes.taut_impact; units c = mu = 1, the
    angle_deg: 45.0            # chain's length 1): the airborne side's angle
    airborne: 0.7              # its length at the start
    gravity: 0.1               # holds the laid chain on the floor
    window: 0.05               # arclength over which the contact's jump and tension are read
    t_end: 0.5
    t_measure: 0.15            # records from here on are measured
  tension_ratios: [0.2, 0.5, 0.8]   # sigma- / (mu c^2) the floor load sets (r series at n_fixed, dt_fixed)
  r_fixed: 0.5                 # the N and dt series' tension ratio
  thresholds:
    kink_deg: 15.0             # a record is kinked above this jump
    slack_tension: 0.01        # and taut above this sigma-, mu c^2
    taut_kinked_min: 0.5       # the tension term is tested where at least this fraction of the records is both

lowering_threshold:            # the line lowered from rest, its speed ramped to V (units a = g = mu = 1, H = mu g a)
  line: {fairlead: 2.0, window: 0.05}   # the fairlead's x; the touchdown's window (arclength)
  measure_height: 1.0          # the touchdown is measured as the fairlead passes a/h = 1 ...
  band: 0.1                    # ... within this of that height, long after the ramp has ended
  speeds: [0.4, 0.5, 0.52, 0.54, 0.56, 0.58, 0.6, 0.62, 0.64, 0.66, 0.7, 0.8, 0.9, 1.0, 1.1]   # rising, sqrt(g a); finer where the lock sets in
  slow_speed: 0.3              # the slowly lowered line: the reaction's noise floor and the claim's control
  surge: {kick: 0.05, duration: 40.0}   # the surge measured: held at a/h = 1, pushed by the lowering's velocities at kick, run this long
  # the protocol's axes, each a series through the fixed line (values, fixed)
  initial_height: {values: [2.6, 3.0, 3.4], fixed: 3.0}   # the fairlead's height at rest, a
  length: {values: [4.5, 5.0, 5.5], fixed: 4.5}           # the line's length, a
  ramp_time: {values: [1.5, 2.0, 3.0], fixed: 2.0}        # the time over which the speed is ramped to V, sqrt(a/g)
  thresholds:
    reaction_min: 0.03         # a record whose floor reaction |P.N| exceeds this (mu g a) is kinked: above the noise floor
                               # (99 % of |P.N| on the slowly lowered line: 0.020 at N = 225, 0.011 at 450, 0.007 at 900)
    slack_tension: 0.05        # a record with sigma- at or below this (mu g a) is slack: apart, never a kink
    kinked_level: 0.5          # a line's threshold: the speed at which this fraction of its taut measuring records is kinked
    lock_level: 0.8            # a line's lock onset: the speed at which its band's criterion first rises through this
    locked_slack_max: 0.05     # the locked state: read over the bands from the onset up with at most this share slack

vibration:                     # a line's fairlead moved up and down (Gobat & Grosenbaugh 2001)
  sweep:                       # the taut sweep (replicate.tasks.vibration_sweep): A omega^2 < g at every point
    line: {length: 5.0, height: 2.0, fairlead: 3.0, window: 0.05, anchored: false}  # held by the tensioner H = mu g a
    omegas: [0.6, 1.0]         # sqrt(g/a)
    peak_speeds: [0.24, 0.48, 0.72, 0.96]   # the fairlead's A omega, sqrt(g a): A = speed / omega
    control: {omega: 1.25, amplitude: 0.8}  # A omega^2 = 1.25 g: the bottom goes slack
    study:                     # the sweep points whose pick-up width is refined in N and dt: slow, fastest taut, fastest
      - {omega: 0.6, peak_speed: 0.48}
      - {omega: 1.0, peak_speed: 0.72}
      - {omega: 0.6, peak_speed: 0.96}
    ramp_periods: 0.5          # the amplitude ramped in over this many periods, then forgotten
    measure_periods: 1.0       # records measured after the ramp
    thresholds:
      reaction_min: 0.05       # mu g a: a floor reaction above this counts (above the measured noise floor)
      slack_tension: 0.05      # mu g a: sigma- at or below this is slack (no wave speed), never a kink
      kinked_fraction: 0.1     # a run kinks at touchdown if this share of its taut laying records is kinked
      turn_angle_deg: 10.0     # the turn width: arclength from the touchdown to this tangent angle
      width_rel_tol: 0.1       # a turn width has converged in N if its error estimate is within this fraction
      taut_min: 0.9            # a study point speaks for a taut line (and decides the pick-up call) if this share of its records is taut

# When a summary reports a Richardson extrapolate in N (replicate.numerics.refinement.study): its measured
# order within [order_min, order_max] and, with four values or more, its error estimate below
# error_fraction of the value; else the values are not converging geometrically.
refinement: {order_min: 0.3, order_max: 10.0, error_fraction: 0.5}

# The thresholds that decide the verdicts of the claims on the status page (config/claims.yaml), by the
# scene whose summary applies them; each is read from this one key (the contact scenes' calls read
# bubble.thresholds and the scenes' own thresholds blocks above).
claims:
  folded_chain:
    error_max: 1.0e-12         # calkin-march, free-fall, energy-balance: the error against the exact law below this
    fall_time_error_max: 1.0e-10   # fall-time: the closed form and the independent ODE route against the reference
  peeling:
    rel_error_max: 1.0e-12     # peeling-numerics: the extremes against mpmath
  lowering_threshold:
    independence_rel: 0.02     # lowering-threshold: the threshold independent of h0, L and the ramp time within this
    violation_max: 0.05        # ... and a reaction on at most this fraction of the taut records below the criterion
    laid_balance_max: 0.02     # ... and sigma- below the lock read as the laid part's balance H + mu s0 x0'' within this (median)

# Numerical parameters, by fidelity preset and scene.
fidelities:
  draft:
    symbolic:
      mutations_per_formula: 2      # typos planted in each derivable formula (mutation study)
    chain:
      hanging:
        n_values: [10, 20, 40, 80]
        modes: 2
        n_sim: 20
        dt_values: [4.0e-3, 2.0e-3, 1.0e-3]
      falling:
        n_values: [50, 100, 200]
        n_fixed: 100
        dt_fixed: 5.0e-5
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4]
      energy:
        n_links: 20
        dt: 1.0e-4
        n_steps: 20000
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4]
        t_order: 1.0
      pickup:                      # a smooth pick-up: dt halving, against dt/16
        n_links: 50
        t_end: 1.0
        dt_values: [7.8125e-3, 3.90625e-3, 1.953125e-3]
        ref_factor: 16
        load: 0.5                  # the energy case: the end pulled up by this force (x M g)
      heap:
        n_values: [50, 100, 200]
        n_fixed: 100
        dt_fixed: 5.0e-5
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4]
      benchmark:
        n_values: [10, 100, 1000]
        link_steps: 200000
        repeats: 2
    folded_discrete:               # the folded chain as a discrete chain: one job per release (N, gap, dt, scheme)
      n_values: [50, 100, 200]
      gaps: [0.01]                 # horizontal gap between the arms at release, a fraction of L
      dt_values: [4.0e-4, 2.0e-4, 1.0e-4]  # sqrt(L/g)
      schemes: [moreau, rattle]    # moreau (string links), moreau-rigid, rattle (rigid, conservative)
      max_halvings: 3              # a piece of the run that fails is redone with dt/2, dt/4, dt/8
      n_fixed: 100                 # the dt series at this N and gap; the N series at the smallest dt, every gap
      gap_fixed: 0.01
      frames_run: {N: 100, gap: 0.01, dt: 1.0e-4, scheme: rattle}   # shown in the snapshots and the animation
      # the finite gap: RATTLE N series at dt for each gap (the offset of t(0.9 L)/t_ff from f = 0,
      # extrapolated in N, fitted by a gap^p); the dt check compares dt and dt_check at n_fixed and
      # gap_fixed (runs of the sweep); the measured p agrees with the derived order within order_tolerance;
      # a gap enters the fit if its extrapolate's error is below resolved_fraction of it
      finite_gap: {gaps: [0.16, 0.12, 0.08, 0.06], n_values: [50, 100, 200], dt: 1.0e-4, dt_check: 2.0e-4, order_tolerance: 0.15, resolved_fraction: 0.5}
    peers:                         # this engine beside MuJoCo (hinge joints) on the folded chain
      n_values: [50]
      gap: 0.01
      dt_values: [4.0e-4, 2.0e-4, 1.0e-4]
      integrators: [RK4, Euler]
      schemes: [rattle, moreau]
    # the contact scenes as at ci (25 s in all): coarser chains do not yet tell smooth from kinked
    bubble: {n_values: [450, 900, 1800], n_fixed: 900, dt_fixed: 2.5e-4, dt_values: [1.0e-3, 5.0e-4, 2.5e-4], record_dt: 0.01, max_halvings: 3}
    # the withdrawal study of the free pick-up: the ideal chain's N series (at every withdrawal time if crossed),
    # its dt and withdrawal-time series at n_fixed; each stiffer case's N series at the fixed withdrawal time
    bubble_withdrawal: {n_values: [225, 450, 900], n_fixed: 450, dt_fixed: 2.5e-4, dt_values: [1.0e-3, 5.0e-4, 2.5e-4], withdraw_times: [0.01, 0.05, 0.2], withdraw_time_fixed: 0.05, cross_withdraw_times: false, stiff_n_values: [225, 450], stiff_cases: [{bending_stiffness: 0.0, lock_radius: 0.03}, {bending_stiffness: 1.2e-5, lock_radius: 0.0}], record_dt: 0.01, max_halvings: 3}
    lowering_threshold: {n_values: [225, 450, 900], n_fixed: 450, dt_fixed: 2.0e-3, dt_values: [4.0e-3, 2.0e-3, 1.0e-3], record_dt: 0.01, max_halvings: 3}
    impact: {n: 1800, dt_values: [5.0e-4, 2.5e-4, 1.25e-4]}   # the bubble's force ratio in dt at its finest N
    taut_impact: {n_values: [200, 400, 800], n_fixed: 400, dt_fixed: 5.0e-5, dt_values: [2.0e-4, 1.0e-4, 5.0e-5], record_dt: 0.005, max_halvings: 3}
    vibration_sweep: {n_values: [50, 100, 200], n_fixed: 100, dt_fixed: 4.0e-3, dt_check: 2.0e-3, record_dt: 0.02, max_halvings: 3}
    peeling:
      n_theta: 80
      n_stiffness: 40
      n_beta: 31
      reference_dps: 50
    admissibility:
      n_angles: 73
      n_theta: 61
      n_speed: 41
      n_arch_height: 8
      n_arch_speed: 20
      arch_tol: 1.0e-6
      n_a_over_h: 30
    folded_chain:
      route: first-integral        # default route of replicate.continuum.folded_chain.solve
      tolerance: 1.0e-6            # relative error the preset asks of every result
      n_output: 200                # uniform output times
      n_end: 50                    # extra outputs, geometric in the falling length
      y_min: 1.0e-9                # smallest falling length written (fraction of l)
      reference_dps: 20            # digits of the mpmath reference
      pareto:                      # the speed/accuracy study: methods x tolerances x f values
        methods: [RK45, DOP853]
        rtols: [1.0e-4, 1.0e-8]
        f_values: [0.0, 0.5]
        repeats: 1
      benchmark:
        repeats: 20
  ci:
    symbolic:
      mutations_per_formula: 3      # typos planted in each derivable formula (mutation study)
    chain:
      hanging:
        n_values: [10, 20, 40, 80, 160, 320]
        modes: 3
        n_sim: 40
        dt_values: [4.0e-3, 2.0e-3, 1.0e-3, 5.0e-4]
      falling:
        n_values: [50, 100, 200, 400]
        n_fixed: 100
        dt_fixed: 2.5e-5
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4, 5.0e-5]
      energy:
        n_links: 20
        dt: 1.0e-4
        n_steps: 100000
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4]
        t_order: 2.0
      pickup:                      # a smooth pick-up: dt halving, against dt/16
        n_links: 50
        t_end: 1.0
        dt_values: [7.8125e-3, 3.90625e-3, 1.953125e-3, 9.765625e-4, 4.8828125e-4]
        ref_factor: 16
        load: 0.5                  # the energy case: the end pulled up by this force (x M g)
      heap:
        n_values: [50, 100, 200, 400]
        n_fixed: 100
        dt_fixed: 2.5e-5
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4, 5.0e-5]
      benchmark:                   # the fit's sizes (N >= 100) and the targets' (10, 1000) on half the steps: 6 CPU-s, not 11
        n_values: [10, 100, 300, 1000, 3000, 10000]
        link_steps: 1000000
        repeats: 3
    folded_discrete:
      n_values: [50, 100, 200, 400]
      gaps: [0.01]
      dt_values: [4.0e-4, 2.0e-4, 1.0e-4]
      schemes: [moreau, rattle]
      max_halvings: 3
      n_fixed: 200
      gap_fixed: 0.01
      frames_run: {N: 200, gap: 0.01, dt: 1.0e-4, scheme: rattle}
      finite_gap: {gaps: [0.16, 0.12, 0.08, 0.06], n_values: [50, 100, 200], dt: 1.0e-4, dt_check: 2.0e-4, order_tolerance: 0.15, resolved_fraction: 0.5}
    peers:                         # the cheapest runs are at 4e-4; the runs at 1e-4 took half the job (9 CPU-s, not 16)
      n_values: [100]
      gap: 0.01
      dt_values: [4.0e-4, 2.0e-4]
      integrators: [RK4, Euler]
      schemes: [rattle, moreau]
    bubble: {n_values: [450, 900, 1800], n_fixed: 900, dt_fixed: 2.5e-4, dt_values: [1.0e-3, 5.0e-4, 2.5e-4], record_dt: 0.01, max_halvings: 3}
    # the withdrawal study at ci: 9 runs, N <= 900 (about 40 CPU-s); the lock needs N >= 900 (its h/R below the turn)
    bubble_withdrawal: {n_values: [225, 450, 900], n_fixed: 450, dt_fixed: 2.5e-4, dt_values: [1.0e-3, 5.0e-4, 2.5e-4], withdraw_times: [0.01, 0.05, 0.2], withdraw_time_fixed: 0.05, cross_withdraw_times: false, stiff_n_values: [225, 450], stiff_cases: [{bending_stiffness: 1.2e-5, lock_radius: 0.0}], record_dt: 0.01, max_halvings: 3}
    lowering_threshold: {n_values: [225, 450, 900], n_fixed: 450, dt_fixed: 2.0e-3, dt_values: [4.0e-3, 2.0e-3, 1.0e-3], record_dt: 0.01, max_halvings: 3}
    impact: {n: 1800, dt_values: [5.0e-4, 2.5e-4, 1.25e-4]}   # the bubble's force ratio in dt at its finest N
    taut_impact: {n_values: [200, 400, 800], n_fixed: 400, dt_fixed: 5.0e-5, dt_values: [2.0e-4, 1.0e-4, 5.0e-5], record_dt: 0.005, max_halvings: 3}
    vibration_sweep: {n_values: [100, 200, 400], n_fixed: 200, dt_fixed: 2.0e-3, dt_check: 1.0e-3, record_dt: 0.02, max_halvings: 3}
    peeling:
      n_theta: 200
      n_stiffness: 100
      n_beta: 61
      reference_dps: 50
    admissibility:
      n_angles: 121
      n_theta: 121
      n_speed: 81
      n_arch_height: 16
      n_arch_speed: 40
      arch_tol: 1.0e-8
      n_a_over_h: 60
    folded_chain:
      route: first-integral
      tolerance: 1.0e-8
      n_output: 1000
      n_end: 200
      y_min: 1.0e-12
      reference_dps: 30
      pareto:                      # the speed/accuracy study: methods x tolerances x f values
        methods: [RK45, DOP853, LSODA]
        rtols: [1.0e-4, 1.0e-6, 1.0e-8, 1.0e-10, 1.0e-12]
        f_values: [0.0, 0.5, 1.0]
        repeats: 3
      benchmark:
        repeats: 50
  publication:
    symbolic:
      mutations_per_formula: 3      # typos planted in each derivable formula (mutation study)
    chain:
      hanging:
        n_values: [10, 20, 40, 80, 160, 320, 640, 1280]
        modes: 3
        n_sim: 80
        dt_values: [4.0e-3, 2.0e-3, 1.0e-3, 5.0e-4, 2.5e-4]
      falling:
        n_values: [50, 100, 200, 400, 800]
        n_fixed: 200
        dt_fixed: 1.25e-5
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4, 5.0e-5, 2.5e-5]
      energy:
        n_links: 20
        dt: 1.0e-4
        n_steps: 100000
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4, 5.0e-5]
        t_order: 2.0
      pickup:                      # a smooth pick-up: dt halving, against dt/16
        n_links: 50
        t_end: 1.0
        dt_values: [7.8125e-3, 3.90625e-3, 1.953125e-3, 9.765625e-4, 4.8828125e-4, 2.44140625e-4]
        ref_factor: 16
        load: 0.5                  # the energy case: the end pulled up by this force (x M g)
      heap:
        n_values: [50, 100, 200, 400, 800]
        n_fixed: 200
        dt_fixed: 1.25e-5
        dt_values: [4.0e-4, 2.0e-4, 1.0e-4, 5.0e-5, 2.5e-5]
      benchmark:
        n_values: [10, 30, 100, 300, 1000, 3000, 10000]
        link_steps: 2000000
        repeats: 3
    folded_discrete:
      n_values: [50, 100, 200, 400, 800]
      gaps: [0.02, 0.01, 0.005]
      dt_values: [4.0e-4, 2.0e-4, 1.0e-4]
      schemes: [moreau, rattle]    # moreau-rigid gives moreau's t(0.9 L) to 1e-11 here
      max_halvings: 3
      n_fixed: 400
      gap_fixed: 0.01
      frames_run: {N: 400, gap: 0.01, dt: 1.0e-4, scheme: rattle}
      finite_gap: {gaps: [0.16, 0.08, 0.04, 0.02, 0.01], n_values: [200, 400, 800], dt: 1.0e-4, dt_check: 2.0e-4, order_tolerance: 0.15, resolved_fraction: 0.5}
    peers:
      n_values: [100, 400]
      gap: 0.01
      dt_values: [8.0e-4, 6.0e-4]  # MuJoCo's RK4 at N = 400: error 1.8e-4 at 8e-4 (17 s), 5.3e-5 at 6e-4 (23 s)
      integrators: [RK4, Euler]
      schemes: [rattle, moreau]
    bubble: {n_values: [450, 900, 1800, 3600], n_fixed: 1800, dt_fixed: 1.25e-4, dt_values: [5.0e-4, 2.5e-4, 1.25e-4], record_dt: 0.01, max_halvings: 3}
    # the withdrawal study at publication: the ideal chain's N series at every withdrawal time; 19 runs, 65 CPU-s
    bubble_withdrawal: {n_values: [450, 900, 1800], n_fixed: 900, dt_fixed: 2.5e-4, dt_values: [1.0e-3, 5.0e-4, 2.5e-4], withdraw_times: [0.01, 0.05, 0.2], withdraw_time_fixed: 0.05, cross_withdraw_times: true, stiff_n_values: [450, 900], stiff_cases: [{bending_stiffness: 0.0, lock_radius: 0.03}, {bending_stiffness: 2.0e-6, lock_radius: 0.0}, {bending_stiffness: 5.0e-6, lock_radius: 0.0}, {bending_stiffness: 1.2e-5, lock_radius: 0.0}], record_dt: 0.01, max_halvings: 3}
    # the lowering threshold from rest: the protocol series at N = 450, dt = 1e-3 (at ci and draft, dt = 2e-3)
    lowering_threshold: {n_values: [225, 450, 900], n_fixed: 450, dt_fixed: 1.0e-3, dt_values: [4.0e-3, 2.0e-3, 1.0e-3], record_dt: 0.01, max_halvings: 3}
    # the bubble's finest chain needs its finest dt: at N = 3600 and dt 2.5e-4 its impact force over the
    # prediction reads 0.52 (0.76 at 1.25e-4)
    impact: {n: 3600, dt_values: [2.5e-4, 1.25e-4, 6.25e-5]}   # the bubble's force ratio in dt at its finest N
    taut_impact: {n_values: [200, 400, 800, 1600], n_fixed: 800, dt_fixed: 2.5e-5, dt_values: [1.0e-4, 5.0e-5, 2.5e-5], record_dt: 0.005, max_halvings: 3}
    vibration_sweep: {n_values: [200, 400, 800], n_fixed: 400, dt_fixed: 1.0e-3, dt_check: 5.0e-4, record_dt: 0.02, max_halvings: 3}
    peeling:
      n_theta: 400
      n_stiffness: 200
      n_beta: 151
      reference_dps: 50
    admissibility:
      n_angles: 241
      n_theta: 241
      n_speed: 161
      n_arch_height: 32
      n_arch_speed: 80
      arch_tol: 1.0e-10
      n_a_over_h: 120
    folded_chain:
      route: first-integral
      tolerance: 1.0e-10
      n_output: 2000
      n_end: 400
      y_min: 1.0e-12
      reference_dps: 40
      pareto:                      # the speed/accuracy study: methods x tolerances x f values
        methods: [RK45, DOP853, LSODA, Radau]
        rtols: [1.0e-4, 1.0e-6, 1.0e-8, 1.0e-10, 1.0e-12]
        f_values: [0.0, 0.5, 1.0]
        repeats: 2                 # best of 2 wall times (10 rtols x 5 f x 5 repeats took 226 s)
      benchmark:
        repeats: 200
