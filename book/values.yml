# The numbers the chapters show, as MyST substitutions ({{ name }}): each names a results file and
# the value in it, in the source syntax of replicate.infra.sources (compact: file#path.to.key, a key holding a
# dot in brackets; file.csv#column[f=0.5] or file.csv#max(column)), and how to show it: the source
# alone, or {source, format, scale, style: code | math | bold | yesno | percent}.  The long form
# (source: {json: ..., path: [...]}) is read as well.
status_claims: status/status.json#counts.claims
status_reproduced: status/status.json#counts.reproduced
status_partly: status/status.json#counts.partly
status_not: status/status.json#counts.not_reproduced
status_headlines: status/status.json#counts.headlines
status_headlines_ok: status/status.json#counts.headlines_ok
status_controls: status/status.json#counts.controls
status_controls_differ: status/status.json#counts.controls_differ
fidelity: {source: status/status.json#provenance.config.fidelity, style: code}
git_commit: {source: status/status.json#provenance.git_commit, style: code}
git_dirty: status/status.json#provenance.git_dirty
numpy_version: status/status.json#provenance.versions.numpy
scipy_version: status/status.json#provenance.versions.scipy
sympy_version: status/status.json#provenance.versions.sympy
mpmath_version: status/status.json#provenance.versions.mpmath
audit_covered: symbolic/audit.json#summary.equations_covered
audit_equations: symbolic/audit.json#summary.n_equations
audit_prose: symbolic/audit.json#summary.n_prose
audit_records: symbolic/audit.json#summary.n_records
audit_holds: symbolic/audit.json#summary.verdicts.holds
audit_holds_if: symbolic/audit.json#summary.verdicts.holds-if
audit_fails: symbolic/audit.json#summary.verdicts.fails
audit_definitions: symbolic/audit.json#summary.verdicts.definition
audit_fail_labels: {source: symbolic/audit.json#summary.fails, style: code}
audit_seconds: {source: symbolic/audit.json#provenance.wall_time_s, format: .1f}
mutants_killed: symbolic/mutations.json#n_killed
mutants: symbolic/mutations.json#n_mutants
kill_rate: {source: symbolic/mutations.json#kill_rate, scale: 100, format: .1f, style: percent}
mutated_formulas: symbolic/mutations.json#n_formulas
mutants_unreadable: symbolic/mutations.json#n_errors
mutation_seconds: {source: symbolic/mutations.json#provenance.wall_time_s, format: .0f}
fall_time_curve_error: {source: folded_chain/fall_time_vs_f.csv#max(rel_error_vs_mpmath), format: .1e}
history_error_max: {source: folded_chain/summary.csv#max(history_error), format: .1e}
default_route: {source: folded_chain/pareto_choice.json#default_route, style: code}
default_is_cheapest: {source: folded_chain/pareto_choice.json#default_is_cheapest, style: yesno}
bench_min_outputs: benchmarks/folded_chain.json#target.min_outputs
bench_max_error: {source: benchmarks/folded_chain.json#target.max_error, format: g}
bench_max_ms: {source: benchmarks/folded_chain.json#target.max_time_s, scale: 1000, format: g}
bench_met: {source: benchmarks/folded_chain.json#meets_target, style: yesno}
bench_worst_ms: {source: benchmarks/folded_chain.json#worst_median_s, scale: 1000, format: .2f}
bench_worst_error: {source: benchmarks/folded_chain.json#worst_error, format: .1e}
bench_platform: {source: benchmarks/folded_chain.json#provenance.platform, style: code}
peel_max_error: {source: peeling/checks.json#max_rel_error, format: .1e}
peel_small_angle: {source: peeling/checks.json#small_angle_coefficient, format: .15g}
peel_force_at_pi: {source: peeling/checks.json#force_at_pi, format: g}
peel_sigma_plus: {source: peeling/checks.json#derivation.sigma_plus_inertial, style: code}
peel_derived_law: {source: peeling/checks.json#derived_equals_law_with_inertia, style: yesno}
peel_quasi_static: {source: peeling/checks.json#quasi_static_equals_rivlin_kendall, style: yesno}
kendall_root: {source: peeling/checks.json#derivation.kendall_root, style: code}
kendall_limit: {source: peeling/checks.json#derivation.kendall_inextensible_limit, style: code}
kendall_tends: {source: peeling/checks.json#kendall_tends_to_rivlin, style: yesno}
arches: admissibility/checks.json#catenary.arches
arch_heights: admissibility/checks.json#catenary.heights
arch_speeds: admissibility/checks.json#catenary.flow_speeds
arch_angle_min: {source: admissibility/checks.json#catenary.contact_angle_range_deg.0, format: .1f}
arch_angle_max: {source: admissibility/checks.json#catenary.contact_angle_range_deg.1, format: .1f}
arch_criterion_holds: {source: admissibility/checks.json#catenary.criterion_holds_everywhere, style: yesno}
arch_min_ratio: {source: admissibility/checks.json#catenary.min_ratio, format: .6f}
arch_catenary_error: {source: admissibility/checks.json#catenary.catenary_error_max, format: .1e}
arch_closed_form_error: {source: admissibility/checks.json#catenary.closed_form_ratio_rel_error_max, format: .1e}
arch_seconds: {source: admissibility/checks.json#catenary.wall_time_s, format: .2f}
lowering_critical: {source: admissibility/checks.json#lowering.critical_speed_at_a_over_h_1, format: .6f}
lowering_agreement: {source: admissibility/checks.json#lowering.closed_form_vs_geometry_rel_error_max, format: .0e}
lowering_max: {source: admissibility/checks.json#lowering.max_critical_speed, format: .4f}
lowering_can_fail: {source: admissibility/checks.json#lowering.criterion_can_fail, style: yesno}
hanging_order_n: {source: chain_validation/summary.json#hanging.order_in_n, format: .2f}
hanging_finest_n: {source: chain_validation/summary.json#hanging.finest_n_rel_error, format: .1e}
hanging_order_dt: {source: chain_validation/summary.json#hanging.order_in_dt, format: .2f}
hanging_finest_dt: {source: chain_validation/summary.json#hanging.finest_dt_rel_error, format: .1e}
falling_order_n: {source: chain_validation/summary.json#falling.order_in_n, format: .2f}
falling_order_force: {source: chain_validation/summary.json#falling.order_in_n_force_ratio, format: .2f}
force_ratio_finest: {source: chain_validation/summary.json#falling.force_ratio_finest, format: .5f}
force_ratio_extrapolated: {source: chain_validation/summary.json#falling.force_ratio_extrapolated, format: .7f}
force_ratio_extrapolation_error: {source: chain_validation/summary.json#falling.force_ratio_extrapolation_error, format: .0e}
falling_order_dt: {source: chain_validation/summary.json#falling.order_in_dt, format: .2f}
falling_vs_discrete: {source: chain_validation/summary.json#falling.impulse_error_vs_discrete_max, format: .1e}
energy_order_dt: {source: chain_validation/summary.json#energy.order_in_dt, format: .2f}
energy_max_error: {source: chain_validation/summary.json#energy.max_rel_energy_error, format: .1e}
energy_drift: {source: chain_validation/summary.json#energy.drift, format: .1e}
energy_steps: chain_validation/summary.json#energy.steps
energy_dt: {source: chain_validation/summary.json#energy.dt, format: g}
energy_links: chain_validation/summary.json#energy.n_links
energy_length_error: {source: chain_validation/summary.json#energy.length_error, format: .1e}
heap_order_n: {source: chain_validation/summary.json#driven.order_in_n, format: .2f}
heap_finest_n: {source: chain_validation/summary.json#driven.finest_n_rel_error, format: .1e}
heap_order_dt: {source: chain_validation/summary.json#driven.order_in_dt, format: .2f}
pulled_tension: {source: chain_validation/summary.json#driven.pulled.max_tension, format: .1e}
pulled_height: {source: chain_validation/summary.json#driven.pulled.max_height, format: .1e}
pulled_speed_error: {source: chain_validation/summary.json#driven.pulled.speed_error, format: .1e}
worst_length_error: {source: chain_validation/summary.json#worst_length_error, format: .1e}
cost_exponents: {source: benchmarks/chain.json#cost_exponent, format: .3f}
cost_linear: {source: benchmarks/chain.json#linear, style: yesno}
target_ns_per_link: {source: benchmarks/chain.json#targets.floor_1000_ns_per_link_step_max, format: g}
measured_ns_per_link: {source: benchmarks/chain.json#floor_1000_ns_per_link_step, format: .1f}
target_us_10: {source: benchmarks/chain.json#targets.floor_10_us_per_step_max, format: g}
measured_us_10: {source: benchmarks/chain.json#floor_10_us_per_step, format: .2f}
cost_targets_met: {source: benchmarks/chain.json#meets_targets, style: yesno}
continuum_t09_f0: {source: folded_discrete/summary.json#continuum_f0, format: .6f}
continuum_t09_f1: {source: folded_discrete/summary.json#continuum_f1, format: .6f}
folded_discrete_runs: folded_discrete/summary.json#runs
folded_discrete_failed: folded_discrete/summary.json#failed_runs
rattle_finest: {source: folded_discrete/summary.json#finest.rattle, format: .4g}
moreau_finest: {source: folded_discrete/summary.json#finest.moreau, format: .4g}
f_effective_order: {source: folded_discrete/summary.json#f_effective_order_in_n, format: .2f}
peers_agreement: {source: benchmarks/peers.json#mujoco_rk4_vs_rattle_rel_diff, format: .1e}
peers_n: benchmarks/peers.json#N
peers_speedup: {source: benchmarks/peers.json#speedup_at_largest_N, format: .0f}
peers_cheapest: {source: benchmarks/peers.json#cheapest, format: .3g}
peers_meets: {source: benchmarks/peers.json#meets_target, style: yesno}
peers_peak_mb: {source: benchmarks/peers.json#peak_rss_mb, format: .0f}
bubble_blade_radius: {source: bubble/summary.json#provenance.config.scene.blade_radius, format: g}
bubble_protrusion: {source: bubble/summary.json#provenance.config.scene.blade_protrusion, format: g}
bubble_back_tension: {source: bubble/summary.json#provenance.config.scene.back_tension, format: g}
bubble_window: {source: bubble/summary.json#provenance.config.scene.window, format: g}
bubble_blade_window: {source: bubble/summary.json#provenance.config.scene.blade_window, format: g}
bubble_free_window: {source: bubble/summary.json#provenance.config.scene.free_window, format: g}
bubble_t_withdraw: {source: bubble/summary.json#provenance.config.scene.t_withdraw, format: g}
bubble_smooth_deg: {source: bubble/summary.json#provenance.config.thresholds.smooth_deg, format: g}
bubble_kink_deg: {source: bubble/summary.json#provenance.config.thresholds.kink_deg, format: g}
bubble_flank: {source: bubble/summary.json#flank_angle_deg, format: .2f}
bubble_blade_pickup_by_n: {source: bubble/summary.json#phases.blade.pickup_jump_deg.by_n, format: .1f}
bubble_free_pickup_by_n: {source: bubble/summary.json#phases.free.pickup_jump_deg.by_n, format: .1f}
bubble_blade_impact_by_n: {source: bubble/summary.json#phases.blade.impact_jump_deg.by_n, format: .1f}
bubble_free_impact_by_n: {source: bubble/summary.json#phases.free.impact_jump_deg.by_n, format: .1f}
bubble_blade_pickup_call: {source: bubble/summary.json#phases.blade.pickup_contact.call, style: bold}
bubble_free_pickup_call: {source: bubble/summary.json#phases.free.pickup_contact.call, style: bold}
bubble_blade_impact_call: {source: bubble/summary.json#phases.blade.impact_contact.call, style: bold}
bubble_free_impact_call: {source: bubble/summary.json#phases.free.impact_contact.call, style: bold}
bubble_blade_pickup_error: {source: bubble/summary.json#blade_pickup_error_finest_deg, format: .1f}
bubble_blade_pickup_floor: {source: bubble/summary.json#phases.blade.pickup_force.finest, format: .1e}
bubble_free_pickup_floor: {source: bubble/summary.json#phases.free.pickup_force.finest, format: .1e}
bubble_force_ratio_by_n: {source: bubble/summary.json#phases.free.impact_force_over_predicted.by_n, format: .2f}
bubble_wave_ratio_by_n: {source: bubble/summary.json#phases.free.pickup_criterion.by_n, format: .3f}
bubble_free_over_blade_by_n: {source: bubble/summary.json#free_pickup_jump_over_blade_by_n, format: .2f}
bubble_carries_blade_kink: {source: bubble/summary.json#free_pickup_carries_blade_kink, style: yesno}
bubble_carried_tolerance: {source: bubble/summary.json#provenance.config.thresholds.carried_kink_rel_tolerance, format: .2f}
bubble_free_impact_change_in_n: {source: bubble/summary.json#phases.free.impact_jump_deg.change_in_n, format: .1f}
bubble_free_impact_change_in_dt: {source: bubble/summary.json#phases.free.impact_jump_deg.change_in_dt, format: .1f}
bubble_force_ratio_change_in_n: {source: bubble/summary.json#phases.free.impact_force_over_predicted.change_in_n, format: .3f}
bubble_force_ratio_change_in_dt: {source: bubble/summary.json#phases.free.impact_force_over_predicted.change_in_dt, format: .3f}
bubble_wave_ratio_change_in_n: {source: bubble/summary.json#phases.free.pickup_criterion.change_in_n, format: .3f}
bubble_blade_pickup_bend_by_n: {source: bubble/summary.json#phases.blade.pickup_bend.by_n, format: .2g}
bubble_blade_pickup_narrowing: {source: bubble/summary.json#phases.blade.pickup_bend.narrowing, format: .2f}
bubble_free_pickup_bend_by_n: {source: bubble/summary.json#phases.free.pickup_bend.by_n, format: .2g}
bubble_free_pickup_narrowing: {source: bubble/summary.json#phases.free.pickup_bend.narrowing, format: .2f}
bubble_blade_impact_bend_by_n: {source: bubble/summary.json#phases.blade.impact_bend.by_n, format: .2g}
bubble_blade_impact_narrowing: {source: bubble/summary.json#phases.blade.impact_bend.narrowing, format: .2f}
bubble_free_impact_bend_by_n: {source: bubble/summary.json#phases.free.impact_bend.by_n, format: .2g}
bubble_free_impact_narrowing: {source: bubble/summary.json#phases.free.impact_bend.narrowing, format: .2f}
bubble_wave_ratio_by_dt: {source: bubble/summary.json#phases.free.pickup_criterion.by_dt, format: .3f}
bubble_free_impact_by_dt: {source: bubble/summary.json#phases.free.impact_jump_deg.by_dt, format: .1f}
bubble_blade_pickup_by_dt: {source: bubble/summary.json#phases.blade.pickup_jump_deg.by_dt, format: .1f}
bubble_blade_pickup_richardson: {source: bubble/summary.json#phases.blade.pickup_jump_deg.richardson, format: .3g}
bubble_error_order: {source: bubble/summary.json#blade_pickup_error_order_in_n, format: .2f}
bubble_cheapest: {source: bubble/summary.json#cheapest_within_tolerance, format: .3g}
bubble_ns_per_link: {source: bubble/summary.json#ns_per_link_step_finest, format: .0f}
bubble_wall: {source: bubble/summary.json#wall_time_s, format: .1f}
bubble_runs: bubble/summary.json#runs
# the lowering threshold from rest (lowering_threshold_summary)
lt_h0: {source: lowering/threshold_summary.json#provenance.config.initial_height.fixed, format: g}
lt_h0_values: {source: lowering/threshold_summary.json#provenance.config.initial_height.values, format: g}
lt_length: {source: lowering/threshold_summary.json#provenance.config.length.fixed, format: g}
lt_length_values: {source: lowering/threshold_summary.json#provenance.config.length.values, format: g}
lt_ramp: {source: lowering/threshold_summary.json#provenance.config.ramp_time.fixed, format: g}
lt_ramp_values: {source: lowering/threshold_summary.json#provenance.config.ramp_time.values, format: g}
lt_hm: {source: lowering/threshold_summary.json#provenance.config.measure_height, format: g}
lt_band: {source: lowering/threshold_summary.json#provenance.config.band, format: g}
lt_speeds: {source: lowering/threshold_summary.json#provenance.config.speeds, format: g}
lt_slow: {source: lowering/threshold_summary.json#provenance.config.slow_speed, format: g}
lt_reaction_min: {source: lowering/threshold_summary.json#provenance.config.thresholds.reaction_min, format: g}
lt_slack_tension: {source: lowering/threshold_summary.json#provenance.config.thresholds.slack_tension, format: g}
lt_level: {source: lowering/threshold_summary.json#provenance.config.thresholds.kinked_level, format: g}
lt_noise: {source: lowering/threshold_summary.json#noise_floor.by_run, format: .4f}
lt_noise_ok: lowering/threshold_summary.json#noise_floor.below_reaction_min
lt_qs: {source: lowering/threshold_summary.json#quasi_static_threshold, format: .4f}
lt_threshold: {source: lowering/threshold_summary.json#threshold.finest, format: .3f}
lt_kinked_max: {source: lowering/threshold_summary.json#kinked_fraction_max, format: .2f}
lt_threshold_by_n: {source: lowering/threshold_summary.json#threshold.by_n, format: .3f}
lt_n: lowering/threshold_summary.json#criterion_threshold.N
lt_dt: {source: lowering/threshold_summary.json#criterion_threshold.dt, format: g}
lt_crit: {source: lowering/threshold_summary.json#criterion_threshold.finest, format: .3f}
lt_crit_by_n: {source: lowering/threshold_summary.json#criterion_threshold.by_n, format: .3f}
lt_crit_by_dt: {source: lowering/threshold_summary.json#criterion_threshold.by_dt, format: .3f}
lt_crit_reason: lowering/threshold_summary.json#criterion_threshold.reason
lt_crit_h0: {source: lowering/threshold_summary.json#criterion_threshold.across.initial_height, format: .3f}
lt_crit_length: {source: lowering/threshold_summary.json#criterion_threshold.across.length, format: .3f}
lt_crit_ramp: {source: lowering/threshold_summary.json#criterion_threshold.across.ramp_time, format: .3f}
lt_crit_spread: {source: lowering/threshold_summary.json#criterion_threshold.spread, format: .3f}
lt_slack: {source: lowering/threshold_summary.json#slack_threshold.finest, format: .3f}
lt_slack_by_n: {source: lowering/threshold_summary.json#slack_threshold.by_n, format: .3f}
lt_slack_by_dt: {source: lowering/threshold_summary.json#slack_threshold.by_dt, format: .3f}
lt_slack_h0: {source: lowering/threshold_summary.json#slack_threshold.across.initial_height, format: .3f}
lt_slack_length: {source: lowering/threshold_summary.json#slack_threshold.across.length, format: .3f}
lt_slack_ramp: {source: lowering/threshold_summary.json#slack_threshold.across.ramp_time, format: .3f}
lt_slack_spread: {source: lowering/threshold_summary.json#slack_threshold.spread, format: .3f}
lt_lock: {source: lowering/threshold_summary.json#lock_onset.finest, format: .3f}
lt_lock_by_n: {source: lowering/threshold_summary.json#lock_onset.by_n, format: .3f}
lt_lock_by_dt: {source: lowering/threshold_summary.json#lock_onset.by_dt, format: .3f}
lt_lock_h0: {source: lowering/threshold_summary.json#lock_onset.across.initial_height, format: .3f}
lt_lock_length: {source: lowering/threshold_summary.json#lock_onset.across.length, format: .3f}
lt_lock_ramp: {source: lowering/threshold_summary.json#lock_onset.across.ramp_time, format: .3f}
lt_lock_spread: {source: lowering/threshold_summary.json#lock_onset.spread, format: .3f}
lt_lock_resolution: {source: lowering/threshold_summary.json#lock_onset.resolution, format: .3f}
lt_lock_resolution_grid: {source: lowering/threshold_summary.json#lock_onset.resolution_with_grid, format: .3f}
lt_lock_bracket_half: {source: lowering/threshold_summary.json#lock_onset.bracket_half_rel, format: .3f}
lt_lock_rise: {source: lowering/threshold_summary.json#lock_onset.rise.median, format: .2f}
lt_lock_rise_min: {source: lowering/threshold_summary.json#lock_onset.rise.min, format: .2f}
lt_lock_rise_max: {source: lowering/threshold_summary.json#lock_onset.rise.max, format: .2f}
lt_above_one: lowering/threshold_summary.json#lock_onset.taut_bands_above_one
lt_above_one_lines: lowering/threshold_summary.json#lock_onset.lines_with_taut_bands_above_one
lt_crit_locked_resolution: {source: lowering/threshold_summary.json#criterion_locked.resolution, format: .3f}
lt_bal_bands_p10: {source: lowering/threshold_summary.json#balance.smooth.bands.p10, format: .2f}
lt_bal_bands_p50: {source: lowering/threshold_summary.json#balance.smooth.bands.p50, format: .2f}
lt_bal_bands_p90: {source: lowering/threshold_summary.json#balance.smooth.bands.p90, format: .2f}
lt_bal_bands_count: lowering/threshold_summary.json#balance.smooth.bands.count
lt_bal_locked_bands_p10: {source: lowering/threshold_summary.json#balance.locked.bands.p10, format: .2f}
lt_bal_locked_bands_p50: {source: lowering/threshold_summary.json#balance.locked.bands.p50, format: .2f}
lt_bal_locked_bands_p90: {source: lowering/threshold_summary.json#balance.locked.bands.p90, format: .2f}
lt_bal_locked_bands_count: lowering/threshold_summary.json#balance.locked.bands.count
lt_crit_resolution: {source: lowering/threshold_summary.json#criterion_threshold.resolution, format: .3f}
lt_lock_level: {source: lowering/threshold_summary.json#provenance.config.thresholds.lock_level, format: g}
lt_locked_slack_max: {source: lowering/threshold_summary.json#provenance.config.thresholds.locked_slack_max, format: g}
lt_crit_locked: {source: lowering/threshold_summary.json#criterion_locked.finest, format: .3f}
lt_crit_locked_by_n: {source: lowering/threshold_summary.json#criterion_locked.by_n, format: .3f}
lt_crit_locked_by_dt: {source: lowering/threshold_summary.json#criterion_locked.by_dt, format: .3f}
lt_crit_locked_spread: {source: lowering/threshold_summary.json#criterion_locked.spread, format: .3f}
lt_sigma_locked: {source: lowering/threshold_summary.json#fixed_line.sigma_locked, format: .2f}
lt_sigma_locked_length: {source: lowering/threshold_summary.json#sigma_locked_across.length, format: .2f}
lt_sdot_locked: {source: lowering/threshold_summary.json#fixed_line.touchdown_speed_locked, format: .2f}
lt_bal_smooth_min: {source: lowering/threshold_summary.json#balance.smooth.min, format: .2f}
lt_bal_smooth_max: {source: lowering/threshold_summary.json#balance.smooth.max, format: .2f}
lt_above: lowering/threshold_summary.json#records.band.above
lt_below: lowering/threshold_summary.json#records.band.below
lt_slack_records: lowering/threshold_summary.json#records.band.slack
lt_rate_above: {source: lowering/threshold_summary.json#records.band.reaction_given_above, format: .3f}
lt_rate_below: {source: lowering/threshold_summary.json#records.band.reaction_given_below, format: .3f}
lt_all_rate_above: {source: lowering/threshold_summary.json#records.all.reaction_given_above, format: .3f}
lt_all_rate_below: {source: lowering/threshold_summary.json#records.all.reaction_given_below, format: .3f}
lt_control_below: {source: lowering/threshold_summary.json#control.reaction_given_below, format: .3f}
lt_control_records: lowering/threshold_summary.json#control.taut
lt_control_above: lowering/threshold_summary.json#control.above
lt_fast_speed: {source: lowering/threshold_summary.json#fixed_line.fastest.speed, format: g}
lt_fast_jump: {source: lowering/threshold_summary.json#fixed_line.fastest.jump_deg_median, format: .0f}
lt_fast_slack: {source: lowering/threshold_summary.json#fixed_line.fastest.slack_fraction, format: .2f}
lt_ramp_over_surge: {source: lowering/threshold_summary.json#fixed_line.ramp_over_surge_period, format: .2f}
lt_descent: {source: lowering/threshold_summary.json#fixed_line.descent_time_at_lock, format: .1f}
lt_descent_over_measured: {source: lowering/threshold_summary.json#fixed_line.descent_over_measured_surge, format: .2f}
lt_surge_period: {source: lowering/threshold_summary.json#surge.period, format: .2f}
lt_surge_estimate: {source: lowering/threshold_summary.json#surge.estimate, format: .2f}
lt_surge_decay: {source: lowering/threshold_summary.json#surge.decay, format: .3f}
lt_surge_sigma_min: {source: lowering/threshold_summary.json#surge.sigma_min, format: .2f}
lt_surge_sigma_max: {source: lowering/threshold_summary.json#surge.sigma_max, format: .2f}
lt_surge_duration: {source: lowering/threshold_summary.json#surge.duration, format: g}
lt_surge_kick: {source: lowering/threshold_summary.json#surge.kick, format: g}
lt_surge_n: lowering/threshold_summary.json#surge.N
lt_surge_amp: {source: lowering/threshold_summary.json#surge.amplitude_first, format: .3f}
lt_runs: lowering/threshold_summary.json#runs
lt_lines: lowering/threshold_summary.json#lines
lt_wall: {source: lowering/threshold_summary.json#wall_time_s, format: .1f}
lt_tol: {source: 'lowering/threshold_summary.json#claims.lowering-threshold.thresholds[claims.lowering_threshold.independence_rel]', format: g}
lt_violation_max: {source: 'lowering/threshold_summary.json#claims.lowering-threshold.thresholds[claims.lowering_threshold.violation_max]', format: g}
cl_lt2_independent: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.independent, style: yesno}
cl_lt2_follows: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.reactions_follow_criterion, style: yesno}
cl_lt2_resolved: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.independence_resolved, style: yesno}
cl_lt2_laid: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.start_enters_through_laid_part, style: yesno}
lt_laid_tol: {source: 'lowering/threshold_summary.json#claims.lowering-threshold.thresholds[claims.lowering_threshold.laid_balance_max]', scale: 100, format: .0f, style: percent}
lt_laid_err: {source: lowering/threshold_summary.json#laid_part.smooth.laid.error.p50, scale: 100, format: .2f, style: percent}
lt_laid_err_p90: {source: lowering/threshold_summary.json#laid_part.smooth.laid.error.p90, scale: 100, format: .1f, style: percent}
lt_laid_count: lowering/threshold_summary.json#laid_part.smooth.laid.error.count
lt_massless_err: {source: lowering/threshold_summary.json#laid_part.smooth.massless.error.p50, scale: 100, format: .0f, style: percent}
lt_massless_p10: {source: lowering/threshold_summary.json#laid_part.smooth.massless.ratio.p10, format: .2f}
lt_massless_p90: {source: lowering/threshold_summary.json#laid_part.smooth.massless.ratio.p90, format: .2f}
lt_qs_laid_err: {source: lowering/threshold_summary.json#laid_part.smooth.quasi_static.error.p50, scale: 100, format: .0f, style: percent}
lt_laid_locked: {source: lowering/threshold_summary.json#laid_part.locked.laid.ratio.p50, format: .2f}
lt_laid_locked_p10: {source: lowering/threshold_summary.json#laid_part.locked.laid.ratio.p10, format: .2f}
lt_laid_locked_p90: {source: lowering/threshold_summary.json#laid_part.locked.laid.ratio.p90, format: .2f}
lt_laid_locked_count: lowering/threshold_summary.json#laid_part.locked.laid.ratio.count
lt_turn_needed: {source: lowering/threshold_summary.json#laid_part.locked_turn_deg.needed.p50, format: .0f}
lt_turn_needed_p10: {source: lowering/threshold_summary.json#laid_part.locked_turn_deg.needed.p10, format: .0f}
lt_turn_needed_p90: {source: lowering/threshold_summary.json#laid_part.locked_turn_deg.needed.p90, format: .0f}
lt_turn_needed_count: lowering/threshold_summary.json#laid_part.locked_turn_deg.needed.count
lt_turn_measured: {source: lowering/threshold_summary.json#laid_part.locked_turn_deg.measured.p50, format: .1f}
lt_qs_onset_length: {source: lowering/threshold_summary.json#quasi_static_onset.by_length, format: .3f}
lt_qs_onset_spread: {source: lowering/threshold_summary.json#quasi_static_onset.spread, scale: 100, format: .1f, style: percent}
lt_qs_onset_massless: {source: lowering/threshold_summary.json#quasi_static_onset.massless, format: .3f}
lt_qs_onset_one: {source: lowering/threshold_summary.json#quasi_static_onset.at_level_one, format: .2f}
cl_lt_laid_err: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.laid_part_balance_error, scale: 100, format: .2f, style: percent}
cl_lt_massless_err: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.massless_laid_part_error, scale: 100, format: .0f, style: percent}
bubble_smooth_narrowing: {source: bubble/summary.json#provenance.config.thresholds.smooth_narrowing, format: .2f}
vsw_length: {source: vibration/sweep.json#provenance.config.line.length, format: g}
vsw_height: {source: vibration/sweep.json#provenance.config.line.height, format: g}
vsw_omegas: {source: vibration/sweep.json#provenance.config.omegas, format: g}
vsw_peak_speeds: {source: vibration/sweep.json#provenance.config.peak_speeds, format: g}
vsw_ramp: {source: vibration/sweep.json#provenance.config.ramp_periods, format: g}
vsw_measure: {source: vibration/sweep.json#provenance.config.measure_periods, format: g}
vsw_n: vibration/sweep.json#provenance.config.n_fixed
vsw_dt: {source: vibration/sweep.json#provenance.config.dt_fixed, format: g}
vsw_n_values: vibration/sweep.json#provenance.config.n_values
vsw_slack: {source: vibration/sweep.json#provenance.config.thresholds.slack_tension, format: g}
vsw_reaction_min: {source: vibration/sweep.json#provenance.config.thresholds.reaction_min, format: g}
vsw_kinked_fraction: {source: vibration/sweep.json#provenance.config.thresholds.kinked_fraction, scale: 100, format: .0f, style: percent}
vsw_turn_angle: {source: vibration/sweep.json#provenance.config.thresholds.turn_angle_deg, format: g}
vsw_width_tol: {source: vibration/sweep.json#provenance.config.thresholds.width_rel_tol, scale: 100, format: .0f, style: percent}
vsw_noise: {source: vibration/sweep.json#noise_floor.reaction, format: .3f}
vsw_slow_criterion_max: {source: vibration/sweep.json#noise_floor.slowest_criterion_max, format: .2g}
vsw_taut_min: {source: vibration/sweep.json#taut_fraction_min, scale: 100, format: .0f, style: percent}
vsw_taut_lo: {source: "vibration/sweep.json#thresholds_by_omega[0.6].taut_fractions", format: .2f}
vsw_taut_hi: {source: "vibration/sweep.json#thresholds_by_omega[1.0].taut_fractions", format: .2f}
vsw_crit_lo: {source: "vibration/sweep.json#thresholds_by_omega[0.6].criterion_medians", format: .2f}
vsw_crit_hi: {source: "vibration/sweep.json#thresholds_by_omega[1.0].criterion_medians", format: .2f}
vsw_geom_lo: {source: "vibration/sweep.json#thresholds_by_omega[0.6].geometric_kink_from", format: g}
vsw_geom_hi: {source: "vibration/sweep.json#thresholds_by_omega[1.0].geometric_kink_from", format: g}
vsw_laid_error: {source: vibration/sweep.json#laid_balance_error_max, format: .3f}
vsw_laid_taut_lo: {source: "vibration/sweep.json#thresholds_by_omega[0.6].laid_balance_taut_fractions", format: .2f}
vsw_laid_taut_hi: {source: "vibration/sweep.json#thresholds_by_omega[1.0].laid_balance_taut_fractions", format: .2f}
vsw_geom_taut_lo: {source: "vibration/sweep.json#thresholds_by_omega[0.6].taut_fraction_there", format: .2f}
vsw_geom_taut_hi: {source: "vibration/sweep.json#thresholds_by_omega[1.0].taut_fraction_there", format: .2f}
vsw_kinked_points: vibration/sweep.json#claims.vibrated-touchdown.measured.down.kinked_points
vsw_points: vibration/sweep.json#claims.vibrated-touchdown.measured.down.smooth_points
vsw_dt_check: {source: vibration/sweep.json#provenance.config.dt_check, format: g}
vsw_pickup_call: {source: vibration/sweep.json#pickup_call, style: bold}
vsw_pickup_call_all: {source: vibration/sweep.json#pickup_call_all, style: bold}
vsw_taut_min_study: {source: vibration/sweep.json#provenance.config.thresholds.taut_min, scale: 100, format: .0f, style: percent}
vsw_control_omega: {source: vibration/sweep.json#control.omega, format: g}
vsw_control_amplitude: {source: vibration/sweep.json#control.amplitude, format: g}
vsw_control_accel: {source: vibration/sweep.json#control.accel_over_g, format: .2f}
vsw_control_taut: {source: vibration/sweep.json#control.taut_fraction, scale: 100, format: .0f, style: percent}
vsw_control_kinked: vibration/sweep.json#control.laying_kinked
vsw_control_width_by_n: {source: vibration/sweep.json#control.laying_width.width, format: .2g}
vsw_control_width_links: {source: vibration/sweep.json#control.laying_width.finest_in_links, format: .2f}
vsw_control_width_call: {source: vibration/sweep.json#control.laying_width.call, style: bold}
vsw_call: {source: vibration/sweep.json#claims.vibrated-touchdown.call, style: bold}
vsw_control_call: {source: vibration/sweep.json#claims.vibrated-touchdown.control.call, style: bold}
vsw_runs: vibration/sweep.json#runs
vsw_wall: {source: vibration/sweep.json#wall_time_s, format: .1f}
pickup_order_rattle: {source: chain_validation/summary.json#pickup.order_in_dt.rattle, format: .2f}
pickup_order_moreau: {source: chain_validation/summary.json#pickup.order_in_dt.moreau, format: .2f}
pickup_fit_rattle: {source: chain_validation/summary.json#pickup.order_fit.rattle, format: .2f}
pickup_fit_moreau: {source: chain_validation/summary.json#pickup.order_fit.moreau, format: .2f}
pickup_schemes_agree: {source: chain_validation/summary.json#pickup.rattle_vs_moreau, format: .1e}
pickup_finest_moreau: {source: chain_validation/summary.json#pickup.moreau_finest_error, format: .1e}
pickup_finest_rattle: {source: chain_validation/summary.json#pickup.rattle_finest_error, format: .1e}
pickup_energy_fit_rattle: {source: chain_validation/summary.json#pickup.energy_order_fit.rattle, format: .2f}
pickup_energy_fit_moreau: {source: chain_validation/summary.json#pickup.energy_order_fit.moreau, format: .2f}
pickup_energy_finest_rattle: {source: chain_validation/summary.json#pickup.rattle_finest_energy_error, format: .1e}
pickup_energy_finest_moreau: {source: chain_validation/summary.json#pickup.moreau_finest_energy_error, format: .1e}
pickup_energy_on_floor: {source: chain_validation/summary.json#pickup.energy_nodes_on_floor_at_end, format: d}
pickup_energy_load: {source: chain_validation/summary.json#pickup.energy_load, format: .2f}
continuum_support_f0: {source: folded_discrete/summary.json#continuum_support_f0, format: .4f}
support_finest_rattle: {source: folded_discrete/summary.json#finest.rattle.support_rel_diff_f0, format: .1e}
support_finest_moreau: {source: folded_discrete/summary.json#finest.moreau.support_rel_diff_f0, format: .1e}
# the status page's claims (book/status.md): each claim's entry, as its scene's summary wrote it
cl_jump_conditions_equations: symbolic/mutations.json#claims.jump-conditions.measured.equations
cl_jump_conditions_counts: symbolic/mutations.json#claims.jump-conditions.measured.counts
cl_jump_conditions_caught: symbolic/mutations.json#claims.jump-conditions.control.measured.caught
cl_jump_conditions_typos: symbolic/mutations.json#claims.jump-conditions.control.measured.typos
cl_jump_conditions_verdict: {source: status/status.json#by_id.jump-conditions.verdict, style: bold}
cl_jump_conditions_thresholds: {source: status/status.json#by_id.jump-conditions.thresholds, format: g}
cl_jump_conditions_control: status/status.json#by_id.jump-conditions.control_summary
cl_invariant_energy_equations: symbolic/mutations.json#claims.invariant-energy.measured.equations
cl_invariant_energy_counts: symbolic/mutations.json#claims.invariant-energy.measured.counts
cl_invariant_energy_caught: symbolic/mutations.json#claims.invariant-energy.control.measured.caught
cl_invariant_energy_typos: symbolic/mutations.json#claims.invariant-energy.control.measured.typos
cl_invariant_energy_verdict: {source: status/status.json#by_id.invariant-energy.verdict, style: bold}
cl_invariant_energy_thresholds: {source: status/status.json#by_id.invariant-energy.thresholds, format: g}
cl_invariant_energy_control: status/status.json#by_id.invariant-energy.control_summary
cl_compatibility_records: symbolic/mutations.json#claims.compatibility.measured.verdicts
cl_compatibility_caught: symbolic/mutations.json#claims.compatibility.control.measured.caught
cl_compatibility_typos: symbolic/mutations.json#claims.compatibility.control.measured.typos
cl_compatibility_verdict: {source: status/status.json#by_id.compatibility.verdict, style: bold}
cl_compatibility_thresholds: {source: status/status.json#by_id.compatibility.thresholds, format: g}
cl_compatibility_control: status/status.json#by_id.compatibility.control_summary
cl_conserving_records: symbolic/mutations.json#claims.conserving.measured.verdicts
cl_conserving_caught: symbolic/mutations.json#claims.conserving.control.measured.caught
cl_conserving_typos: symbolic/mutations.json#claims.conserving.control.measured.typos
cl_conserving_verdict: {source: status/status.json#by_id.conserving.verdict, style: bold}
cl_conserving_thresholds: {source: status/status.json#by_id.conserving.thresholds, format: g}
cl_conserving_control: status/status.json#by_id.conserving.control_summary
cl_kinematics_records: symbolic/mutations.json#claims.kinematics.measured.verdicts
cl_kinematics_caught: symbolic/mutations.json#claims.kinematics.control.measured.caught
cl_kinematics_typos: symbolic/mutations.json#claims.kinematics.control.measured.typos
cl_kinematics_verdict: {source: status/status.json#by_id.kinematics.verdict, style: bold}
cl_kinematics_thresholds: {source: status/status.json#by_id.kinematics.thresholds, format: g}
cl_kinematics_control: status/status.json#by_id.kinematics.control_summary
cl_asymmetry_records: symbolic/mutations.json#claims.asymmetry.measured.verdicts
cl_asymmetry_caught: symbolic/mutations.json#claims.asymmetry.control.measured.caught
cl_asymmetry_typos: symbolic/mutations.json#claims.asymmetry.control.measured.typos
cl_asymmetry_verdict: {source: status/status.json#by_id.asymmetry.verdict, style: bold}
cl_asymmetry_thresholds: {source: status/status.json#by_id.asymmetry.thresholds, format: g}
cl_asymmetry_control: status/status.json#by_id.asymmetry.control_summary
cl_catenary_records: symbolic/mutations.json#claims.catenary.measured.verdicts
cl_catenary_caught: symbolic/mutations.json#claims.catenary.control.measured.caught
cl_catenary_typos: symbolic/mutations.json#claims.catenary.control.measured.typos
cl_catenary_verdict: {source: status/status.json#by_id.catenary.verdict, style: bold}
cl_catenary_thresholds: {source: status/status.json#by_id.catenary.thresholds, format: g}
cl_catenary_control: status/status.json#by_id.catenary.control_summary
cl_kink_criterion_records: symbolic/mutations.json#claims.kink-criterion.measured.verdicts
cl_kink_criterion_caught: symbolic/mutations.json#claims.kink-criterion.control.measured.caught
cl_kink_criterion_typos: symbolic/mutations.json#claims.kink-criterion.control.measured.typos
cl_kink_criterion_verdict: {source: status/status.json#by_id.kink-criterion.verdict, style: bold}
cl_kink_criterion_thresholds: {source: status/status.json#by_id.kink-criterion.thresholds, format: g}
cl_kink_criterion_control: status/status.json#by_id.kink-criterion.control_summary
cl_clausius_duhem_equations: symbolic/mutations.json#claims.clausius-duhem.measured.equations
cl_clausius_duhem_counts: symbolic/mutations.json#claims.clausius-duhem.measured.counts
cl_clausius_duhem_caught: symbolic/mutations.json#claims.clausius-duhem.control.measured.caught
cl_clausius_duhem_typos: symbolic/mutations.json#claims.clausius-duhem.control.measured.typos
cl_clausius_duhem_verdict: {source: status/status.json#by_id.clausius-duhem.verdict, style: bold}
cl_clausius_duhem_thresholds: {source: status/status.json#by_id.clausius-duhem.thresholds, format: g}
cl_clausius_duhem_control: status/status.json#by_id.clausius-duhem.control_summary
cl_folded_chain_virga_records: symbolic/mutations.json#claims.folded-chain-virga.measured.verdicts
cl_folded_chain_virga_caught: symbolic/mutations.json#claims.folded-chain-virga.control.measured.caught
cl_folded_chain_virga_typos: symbolic/mutations.json#claims.folded-chain-virga.control.measured.typos
cl_folded_chain_virga_verdict: {source: status/status.json#by_id.folded-chain-virga.verdict, style: bold}
cl_folded_chain_virga_thresholds: {source: status/status.json#by_id.folded-chain-virga.thresholds, format: g}
cl_folded_chain_virga_control: status/status.json#by_id.folded-chain-virga.control_summary
cl_rivlin_kendall_records: symbolic/mutations.json#claims.rivlin-kendall.measured.verdicts
cl_rivlin_kendall_caught: symbolic/mutations.json#claims.rivlin-kendall.control.measured.caught
cl_rivlin_kendall_typos: symbolic/mutations.json#claims.rivlin-kendall.control.measured.typos
cl_rivlin_kendall_verdict: {source: status/status.json#by_id.rivlin-kendall.verdict, style: bold}
cl_rivlin_kendall_thresholds: {source: status/status.json#by_id.rivlin-kendall.thresholds, format: g}
cl_rivlin_kendall_control: status/status.json#by_id.rivlin-kendall.control_summary
cl_pile_kinematics_records: symbolic/mutations.json#claims.pile-kinematics.measured.verdicts
cl_pile_kinematics_caught: symbolic/mutations.json#claims.pile-kinematics.control.measured.caught
cl_pile_kinematics_typos: symbolic/mutations.json#claims.pile-kinematics.control.measured.typos
cl_pile_kinematics_verdict: {source: status/status.json#by_id.pile-kinematics.verdict, style: bold}
cl_pile_kinematics_thresholds: {source: status/status.json#by_id.pile-kinematics.thresholds, format: g}
cl_pile_kinematics_control: status/status.json#by_id.pile-kinematics.control_summary
cl_cm_error: {source: folded_chain/claims.json#claims.calkin-march.measured.error, format: .1e}
cl_cm_time: {source: folded_chain/claims.json#claims.calkin-march.measured.fall_time, format: .12f}
cl_cm_ratio: {source: folded_chain/claims.json#claims.calkin-march.measured.fall_time_freefall_ratio, format: .10f}
cl_cm_ctrl_time: {source: folded_chain/claims.json#claims.calkin-march.control.measured.calkin_march_fall_time, format: .6f}
cl_cm_ctrl_fall: {source: folded_chain/claims.json#claims.calkin-march.control.measured.fall_time, format: .6f}
cl_cm_ctrl_off: {source: folded_chain/claims.json#claims.calkin-march.control.measured.rel_error, format: .1e}
cl_calkin_march_verdict: {source: status/status.json#by_id.calkin-march.verdict, style: bold}
cl_calkin_march_thresholds: {source: status/status.json#by_id.calkin-march.thresholds, format: g}
cl_calkin_march_control: status/status.json#by_id.calkin-march.control_summary
cl_ff_error: {source: folded_chain/claims.json#claims.free-fall.measured.error, format: .1e}
cl_ff_time: {source: folded_chain/claims.json#claims.free-fall.measured.fall_time, format: .12f}
cl_ff_ctrl_fall: {source: folded_chain/claims.json#claims.free-fall.control.measured.fall_time, format: .6f}
cl_ff_ctrl_off: {source: folded_chain/claims.json#claims.free-fall.control.measured.rel_error, format: .1e}
cl_free_fall_verdict: {source: status/status.json#by_id.free-fall.verdict, style: bold}
cl_free_fall_thresholds: {source: status/status.json#by_id.free-fall.thresholds, format: g}
cl_free_fall_control: status/status.json#by_id.free-fall.control_summary
cl_ft_n: folded_chain/claims.json#claims.fall-time.measured.n_f
cl_ft_dps: folded_chain/claims.json#claims.fall-time.measured.reference_dps
cl_ft_error: {source: folded_chain/claims.json#claims.fall-time.measured.rel_error_max, format: .1e}
cl_ft_quad: {source: folded_chain/claims.json#claims.fall-time.measured.quadrature_rel_error_max, format: .1e}
cl_ft_ode: {source: folded_chain/claims.json#claims.fall-time.measured.ode_rel_error_max, format: .1e}
cl_fall_time_verdict: {source: status/status.json#by_id.fall-time.verdict, style: bold}
cl_fall_time_thresholds: {source: status/status.json#by_id.fall-time.thresholds, format: g}
cl_fall_time_control: status/status.json#by_id.fall-time.control_summary
cl_eb_residual: {source: folded_chain/claims.json#claims.energy-balance.measured.residual_max, format: .1e}
cl_eb_budget: {source: folded_chain/claims.json#claims.energy-balance.measured.budget_residual_max, format: .1e}
cl_eb_ctrl_f: {source: folded_chain/claims.json#claims.energy-balance.control.measured.f, format: g}
cl_eb_ctrl_lost: {source: folded_chain/claims.json#claims.energy-balance.control.measured.budget_residual, format: .3f}
cl_energy_balance_verdict: {source: status/status.json#by_id.energy-balance.verdict, style: bold}
cl_energy_balance_thresholds: {source: status/status.json#by_id.energy-balance.thresholds, format: g}
cl_energy_balance_control: status/status.json#by_id.energy-balance.control_summary
cl_am_impact: {source: admissibility/checks.json#claims.admissibility-maps.measured.impact_admissible_fraction_where_reaction, format: .0%}
cl_am_pickup: admissibility/checks.json#claims.admissibility-maps.measured.pickup_admissible_points
cl_am_points: admissibility/checks.json#claims.admissibility-maps.measured.pickup_points
cl_am_e: {source: admissibility/checks.json#claims.admissibility-maps.measured.E_two_ways_max_difference, format: .0e}
cl_admissibility_maps_verdict: {source: status/status.json#by_id.admissibility-maps.verdict, style: bold}
cl_admissibility_maps_thresholds: {source: status/status.json#by_id.admissibility-maps.thresholds, format: g}
cl_admissibility_maps_control: status/status.json#by_id.admissibility-maps.control_summary
cl_ka_arches: admissibility/checks.json#claims.kink-criterion-arches.measured.arches
cl_ka_heights: admissibility/checks.json#claims.kink-criterion-arches.measured.heights
cl_ka_speeds: admissibility/checks.json#claims.kink-criterion-arches.measured.flow_speeds
cl_ka_cf: {source: admissibility/checks.json#claims.kink-criterion-arches.measured.closed_form_ratio_rel_error_max, format: .0e}
cl_ka_holds: {source: admissibility/checks.json#claims.kink-criterion-arches.measured.criterion_holds_everywhere, style: yesno}
cl_ka_min: {source: admissibility/checks.json#claims.kink-criterion-arches.measured.min_ratio, format: .4f}
cl_ka_smooth: admissibility/checks.json#claims.kink-criterion-arches.measured.lowering_smooth
cl_ka_examples: admissibility/checks.json#claims.kink-criterion-arches.measured.lowering_examples
cl_ka_vc: {source: admissibility/checks.json#claims.kink-criterion-arches.measured.lowering_critical_speed_at_a_over_h_1, format: .3f}
cl_kink_criterion_arches_verdict: {source: status/status.json#by_id.kink-criterion-arches.verdict, style: bold}
cl_kink_criterion_arches_thresholds: {source: status/status.json#by_id.kink-criterion-arches.thresholds, format: g}
cl_kink_criterion_arches_control: status/status.json#by_id.kink-criterion-arches.control_summary
cl_pn_error: {source: peeling/checks.json#claims.peeling-numerics.measured.max_rel_error, format: .0e}
cl_pn_coef: {source: peeling/checks.json#claims.peeling-numerics.measured.small_angle_coefficient, format: .12g}
cl_pn_kendall: {source: peeling/checks.json#claims.peeling-numerics.measured.kendall_tends_to_rivlin, style: yesno}
cl_pn_derived: {source: peeling/checks.json#claims.peeling-numerics.measured.derived_equals_law_with_inertia, style: yesno}
cl_pn_qs: {source: peeling/checks.json#claims.peeling-numerics.measured.quasi_static_equals_rivlin_kendall, style: yesno}
cl_peeling_numerics_verdict: {source: status/status.json#by_id.peeling-numerics.verdict, style: bold}
cl_peeling_numerics_thresholds: {source: status/status.json#by_id.peeling-numerics.thresholds, format: g}
cl_peeling_numerics_control: status/status.json#by_id.peeling-numerics.control_summary
cl_bb_jumps: {source: bubble/summary.json#claims.bubble-blade-pickup.measured.jump_deg_by_n, format: .1f}
cl_bb_call: {source: bubble/summary.json#claims.bubble-blade-pickup.measured.call, style: bold}
cl_bb_flank: {source: bubble/summary.json#claims.bubble-blade-pickup.measured.flank_angle_deg, format: .2f}
cl_bb_off: {source: bubble/summary.json#claims.bubble-blade-pickup.measured.error_finest_deg, format: .1f}
cl_bb_floor: {source: bubble/summary.json#claims.bubble-blade-pickup.measured.floor_force_finest, format: .1e}
cl_bb_ctrl_jumps: {source: bubble/summary.json#claims.bubble-blade-pickup.control.measured.jump_deg_by_n, format: .1f}
cl_bb_ctrl_call: {source: bubble/summary.json#claims.bubble-blade-pickup.control.measured.call, style: bold}
cl_bubble_blade_pickup_verdict: {source: status/status.json#by_id.bubble-blade-pickup.verdict, style: bold}
cl_bubble_blade_pickup_thresholds: {source: status/status.json#by_id.bubble-blade-pickup.thresholds, format: g}
cl_bubble_blade_pickup_control: status/status.json#by_id.bubble-blade-pickup.control_summary
cl_bf_calls: {source: bubble/withdrawal.json#digest.calls, style: bold}
cl_bf_widths: {source: bubble/withdrawal.json#digest.width_by_tau, format: .3g}
cl_bf_narrowing: {source: "bubble/withdrawal.json#fixed.turn_width.narrowing", format: .2f}
cl_bf_over: {source: "bubble/withdrawal.json#fixed.width_over_dispersive_by_n", format: .2f}
cl_bf_ratio: {source: "bubble/withdrawal.json#fixed.contact_speed_over_wave_speed.by_n", format: .3f}
cl_bf_gravity: {source: bubble/withdrawal.json#gravity.gravity_smooths, style: yesno}
cl_bf_blade_narrowing: {source: "bubble/withdrawal.json#fixed.blade_turn_width.narrowing", format: .2f}
cl_bf_ctrl_call: {source: bubble/withdrawal.json#claims.bubble-free-pickup.control.measured.call, style: bold}
cl_bfs_calls: {source: bubble/withdrawal.json#digest.stiff_calls, style: bold}
cl_bfs_widths: {source: bubble/withdrawal.json#digest.stiff_widths, format: .3g}
cl_bfs_predicted: {source: bubble/withdrawal.json#digest.stiff_predicted, format: .3g}
cl_bfs_ctrl_call: {source: bubble/withdrawal.json#claims.bubble-free-pickup-stiff.control.measured.call, style: bold}
cl_bubble_free_pickup_verdict: {source: status/status.json#by_id.bubble-free-pickup.verdict, style: bold}
cl_bubble_free_pickup_thresholds: {source: status/status.json#by_id.bubble-free-pickup.thresholds, format: g}
cl_bubble_free_pickup_control: status/status.json#by_id.bubble-free-pickup.control_summary
cl_bi_blade: {source: impact/summary.json#claims.bubble-impact.measured.blade.kinked_fraction, format: .2f}
cl_bi_blade_kinked: {source: impact/summary.json#claims.bubble-impact.measured.blade.kinked_mean_deg, format: .1f}
cl_bi_free: {source: impact/summary.json#claims.bubble-impact.measured.free.kinked_fraction, format: .2f}
cl_bi_ctrl: {source: impact/summary.json#claims.bubble-impact.control.call, style: bold}
cl_bubble_impact_verdict: {source: status/status.json#by_id.bubble-impact.verdict, style: bold}
cl_bubble_impact_thresholds: {source: status/status.json#by_id.bubble-impact.thresholds, format: g}
cl_bubble_impact_control: status/status.json#by_id.bubble-impact.control_summary
cl_if_bubble: {source: impact/summary.json#claims.impact-force.measured.force_over_predicted, format: .3f}
cl_if_bubble_change_dt: {source: impact/summary.json#claims.impact-force.measured.change_in_dt, format: .3f}
cl_if_ctrl: {source: impact/summary.json#claims.impact-force.control.measured.predicted, format: .4f}
cl_if_taut: {source: impact/summary.json#claims.impact-force.measured.taut.taut_kinked_fraction, format: .2f}
cl_if_taut_slack: {source: impact/summary.json#claims.impact-force.measured.taut.slack_fraction, format: .2f}
cl_if_taut_tested: {source: impact/summary.json#claims.impact-force.measured.taut.tension_term_tested, style: yesno}
cl_impact_force_verdict: {source: status/status.json#by_id.impact-force.verdict, style: bold}
cl_impact_force_thresholds: {source: status/status.json#by_id.impact-force.thresholds, format: g}
cl_impact_force_control: status/status.json#by_id.impact-force.control_summary
cl_lt_threshold: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.threshold, format: .3f}
cl_lt_crit: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.criterion_threshold, format: .3f}
cl_lt_slack: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.slack_threshold, format: .3f}
cl_lt_n: lowering/threshold_summary.json#claims.lowering-threshold.measured.N
cl_lt_vc: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.quasi_static_threshold, format: .3f}
cl_lt_spread: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.criterion_spread, format: .3f}
cl_lt_above: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.records.reaction_given_above, format: .3f}
cl_lt_below: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.records.reaction_given_below, format: .3f}
cl_lt_lock: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.lock_onset, format: .3f}
cl_lt_lock_spread: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.lock_onset_spread, format: .3f}
cl_lt_lock_resolution_grid: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.lock_onset_resolution_with_grid, format: .3f}
cl_lt_crit_locked: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.criterion_locked, format: .3f}
cl_lt_bal_smooth: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.smooth_touchdown_balance.smooth.median, format: .2f}
cl_lt_bal_locked: {source: lowering/threshold_summary.json#claims.lowering-threshold.measured.smooth_touchdown_balance.locked.median, format: .2f}
cl_lowering_threshold_verdict: {source: status/status.json#by_id.lowering-threshold.verdict, style: bold}
cl_lowering_threshold_thresholds: {source: status/status.json#by_id.lowering-threshold.thresholds, format: g}
cl_lowering_threshold_control: status/status.json#by_id.lowering-threshold.control_summary
cl_vt_kinked_points: vibration/sweep.json#claims.vibrated-touchdown.measured.down.kinked_points
cl_vt_smooth_points: vibration/sweep.json#claims.vibrated-touchdown.measured.down.smooth_points
cl_vt_threshold: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.down.threshold, format: g}
cl_vt_found: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.down.found, style: yesno}
cl_vt_taut_min: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.taut_fraction_min, scale: 100, format: .0f, style: percent}
cl_vt_noise: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.noise_floor.reaction, format: .3f}
cl_vt_noise_ok: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.noise_floor.above, style: yesno}
cl_vt_width_call: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.pickup_width, style: bold}
cl_vt_width: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.pickup_width_finest, format: .3f}
cl_vt_width_speeds: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.pickup_study_speeds, format: g}
cl_vt_width_taut: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.pickup_study_taut, style: yesno}
cl_vt_width_calls: vibration/sweep.json#claims.vibrated-touchdown.measured.pickup_width_calls
cl_vt_width_error: {source: vibration/sweep.json#claims.vibrated-touchdown.measured.pickup_width_error, format: .1e}
cl_vibrated_touchdown_verdict: {source: status/status.json#by_id.vibrated-touchdown.verdict, style: bold}
cl_vibrated_touchdown_thresholds: {source: status/status.json#by_id.vibrated-touchdown.thresholds, format: g}
cl_vibrated_touchdown_control: status/status.json#by_id.vibrated-touchdown.control_summary
audit_errors: symbolic/audit.json#summary.verdicts.error
audit_unchecked: {source: symbolic/audit.json#summary.unchecked, style: code}
mutants_crashed: symbolic/mutations.json#n_crashes
ms_speeds: {source: bubble/characteristics.json#derivations.characteristic_speeds, style: math}
ms_invariants_hold: {source: bubble/characteristics.json#derivations.riemann_invariants_transported, style: yesno}
ms_dalembert_holds: {source: bubble/characteristics.json#derivations.dalembert_solves, style: yesno}
ms_modified_holds: {source: bubble/characteristics.json#derivations.momentum_jump_modified_holds, style: yesno}
ms_basis_holds: {source: bubble/characteristics.json#derivations.momentum_jump_basis_holds, style: yesno}
ms_energy_holds: {source: bubble/characteristics.json#derivations.energy_measure_final_holds, style: yesno}
ms_free_speeds: {source: bubble/characteristics.json#derivations.free_kink_speeds, style: math}
ms_free_tension_continuous: {source: bubble/characteristics.json#derivations.free_kink_tension_continuous, style: yesno}
ms_free_energy_zero: {source: bubble/characteristics.json#derivations.free_kink_energy_zero, style: yesno}
ms_rate_holds: {source: bubble/characteristics.json#derivations.kink_angle_rate_holds, style: yesno}
ms_blade_speed: {source: bubble/characteristics.json#blade_speed_finest, format: .3f}
ms_wave_at_release: {source: bubble/characteristics.json#wave_speed_at_release_finest, format: .3f}
ms_split_flank: {source: bubble/characteristics.json#release_split_finest.flank.free_angle_deg, format: .1f}
ms_split_measured: {source: bubble/characteristics.json#release_split_finest.measured.free_angle_deg, format: .1f}
ms_split_back_flank: {source: bubble/characteristics.json#release_split_finest.flank.back_angle_deg, format: .1f}
ms_withdraw_time: {source: bubble/characteristics.json#withdraw_time, format: .3g}
ms_fan_width: {source: bubble/characteristics.json#release_fan_width, format: .4f}
ms_bend_by_n: {source: bubble/characteristics.json#free_pickup_bend.by_n, format: .4f}
ms_sigma_ratio_by_n: {source: bubble/characteristics.json#sigma_over_predicted.by_n, format: .3f}
ms_tolerance: {source: bubble/characteristics.json#tolerance, format: .2f}
ms_tension_continuous: {source: bubble/characteristics.json#tension_continuous_finest, style: yesno}
ms_sdot_measured_by_n: {source: bubble/characteristics.json#sdot_measured.by_n, format: .3f}
ms_sdot_predicted_by_n: {source: bubble/characteristics.json#sdot_predicted.by_n, format: .3f}
ms_sdot_ratio_by_n: {source: bubble/characteristics.json#sdot_over_predicted.by_n, format: .3f}
ms_sdot_ratio_by_dt: {source: bubble/characteristics.json#sdot_over_predicted.by_dt, format: .3f}
ms_sdot_airborne_by_n: {source: bubble/characteristics.json#sdot_over_airborne_wave.by_n, format: .3f}
ms_lab_measured_by_n: {source: bubble/characteristics.json#lab_speed_measured.by_n, format: .3f}
ms_lab_predicted_by_n: {source: bubble/characteristics.json#lab_speed_predicted.by_n, format: .3f}
ms_deficit_orders: {source: bubble/characteristics.json#speed_deficit_local_orders, format: .2f}
ms_speed_extrapolated: {source: bubble/characteristics.json#speed_extrapolated, format: .3f}
ms_on_characteristic: {source: bubble/characteristics.json#speed_on_characteristic_finest, style: yesno}
ms_tends: {source: bubble/characteristics.json#speed_tends_to_characteristic, style: yesno}
ms_gravity_alone_by_n: {source: bubble/characteristics.json#theta_change_gravity_alone_deg.by_n, format: .1f}
ms_acc_by_n: {source: bubble/characteristics.json#contact_acceleration.by_n, format: .2f}
ms_theta_predicted_by_n: {source: bubble/characteristics.json#theta_change_predicted_deg.by_n, format: .1f}
ms_theta_measured_by_n: {source: bubble/characteristics.json#theta_change_measured_deg.by_n, format: .1f}
ms_free_angle_by_n: {source: bubble/characteristics.json#free_angle_deg.by_n, format: .1f}
ms_keeps: {source: bubble/characteristics.json#acceleration_keeps_kink, style: yesno}
ms_sdot_ratio_change_in_dt: {source: bubble/characteristics.json#sdot_over_predicted.change_in_dt, format: .3f}
ms_blade_effective_tension: {source: bubble/characteristics.json#blade_effective_tension_finest, format: .2f}
ms_angle_band: {source: bubble/characteristics.json#angle_band, format: .3f}
ms_free_window_angle_by_n: {source: bubble/characteristics.json#free_window_angle_deg.by_n, format: .1f}
ms_theta_error: {source: bubble/characteristics.json#theta_change_error_deg, format: .1f}
ms_law_explains: {source: bubble/characteristics.json#transport_law_explains_kept_angle, style: yesno}
ms_keeps_fraction: {source: bubble/characteristics.json#keeps_fraction, format: .2f}
ms_law_fraction: {source: bubble/characteristics.json#law_fraction, format: .2f}
gap_rigid_speed: {source: folded_discrete/summary.json#finite_gap.derived.rigid_fold_speed_squared, style: code}
gap_rigid_offset: {source: folded_discrete/summary.json#finite_gap.derived.rigid_fold_offset_worst, format: .1e}
gap_release_pull: {source: folded_discrete/summary.json#finite_gap.derived.release_pull, style: code}
gap_pull_gap: {source: folded_discrete/summary.json#finite_gap.derived.release_pull_check.gap, format: g}
gap_pull_continuum: {source: folded_discrete/summary.json#finite_gap.derived.release_pull_check.continuum, format: .5f}
gap_pull_discrete: {source: folded_discrete/summary.json#finite_gap.derived.release_pull_check.extrapolated, format: .5f}
gap_pull_difference: {source: folded_discrete/summary.json#finite_gap.derived.release_pull_check.relative_difference, format: .1e}
gap_predicted_order: {source: folded_discrete/summary.json#finite_gap.derived.predicted_order, format: g}
gap_predicted_coefficient: {source: folded_discrete/summary.json#finite_gap.derived.predicted_coefficient_small_gap, format: .4f}
gap_fit_a: {source: folded_discrete/summary.json#finite_gap.fit.a, format: .3f}
gap_fit_a_error: {source: folded_discrete/summary.json#finite_gap.fit.a_error, format: .3f}
gap_fit_p: {source: folded_discrete/summary.json#finite_gap.fit.p, format: .3f}
gap_fit_p_error: {source: folded_discrete/summary.json#finite_gap.fit.p_error, format: .3f}
gap_fit_gaps: {source: folded_discrete/summary.json#finite_gap.fit.gaps, format: g}
gap_order_tolerance: {source: folded_discrete/summary.json#finite_gap.order_tolerance, format: g}
gap_order_agrees: {source: folded_discrete/summary.json#finite_gap.order_agrees, style: bold}
gap_dt_check: {source: folded_discrete/summary.json#finite_gap.dt_check.t09_difference, format: .1e}
gap_dt_check_n: {source: folded_discrete/summary.json#finite_gap.dt_check.N, format: d}
gap_dt_check_gap: {source: folded_discrete/summary.json#finite_gap.dt_check.gap, format: g}
gap_runs: {source: folded_discrete/summary.json#finite_gap.runs, format: d}
gap_wall: {source: folded_discrete/summary.json#finite_gap.wall_time_s, format: .0f}
gap_order_excess: {source: folded_discrete/summary.json#finite_gap.order_excess, format: .2f}
gap_estimate_ratio: {source: folded_discrete/summary.json#finite_gap.estimate_over_measured, format: .2f}
gap_next_order: {source: folded_discrete/summary.json#finite_gap.derived.next_order, format: g}
gap_two_coefficients: {source: folded_discrete/summary.json#finite_gap.fit_derived_orders.coefficients, format: .4f}
gap_two_errors: {source: folded_discrete/summary.json#finite_gap.fit_derived_orders.errors, format: .4f}
gap_two_chi2: {source: folded_discrete/summary.json#finite_gap.fit_derived_orders.chi2_per_dof, format: .2g}
gap_alt_chi2: {source: folded_discrete/summary.json#finite_gap.fit_without_leading_order.chi2_per_dof, format: .2g}
gap_leading_supported: {source: folded_discrete/summary.json#finite_gap.leading_order_supported, style: bold}
gap_resolved_fraction: folded_discrete/summary.json#finite_gap.resolved_fraction
# the withdrawal study of the free pick-up (results/bubble/withdrawal.json)
wd_band: {source: bubble/withdrawal.json#provenance.config.withdrawal.band, format: g}
wd_window: {source: bubble/withdrawal.json#provenance.config.withdrawal.window, format: g}
wd_taus: {source: bubble/withdrawal.json#digest.withdraw_times, format: g}
wd_tau_fixed: {source: bubble/withdrawal.json#digest.withdraw_time_fixed, format: g}
wd_runs: bubble/withdrawal.json#digest.runs
wd_wall: {source: bubble/withdrawal.json#wall_time_s, format: .0f}
wd_plateau_by_n: {source: "bubble/withdrawal.json#fixed.plateau_deg.by_n", format: .1f}
wd_width_by_n: {source: "bubble/withdrawal.json#fixed.turn_width.by_n", format: .3g}
wd_width_narrowing: {source: "bubble/withdrawal.json#fixed.turn_width.narrowing", format: .2f}
wd_call: {source: "bubble/withdrawal.json#fixed.call", style: bold}
wd_blade_width_by_n: {source: "bubble/withdrawal.json#fixed.blade_turn_width.by_n", format: .3g}
wd_blade_narrowing: {source: "bubble/withdrawal.json#fixed.blade_turn_width.narrowing", format: .2f}
wd_speed_by_n: {source: "bubble/withdrawal.json#fixed.contact_speed_over_wave_speed.by_n", format: .3f}
wd_width_over_dispersive: {source: "bubble/withdrawal.json#fixed.width_over_dispersive_by_n", format: .2f}
wd_calls: {source: bubble/withdrawal.json#digest.calls, style: bold}
wd_width_by_tau: {source: bubble/withdrawal.json#digest.width_by_tau, format: .3g}
wd_smooth_after: {source: bubble/withdrawal.json#digest.smooth_after, format: .2f}
wd_smooth_width: {source: bubble/withdrawal.json#provenance.config.thresholds.smooth_width, format: g}
wd_airy_step: {source: bubble/withdrawal.json#digest.airy_step_width, format: .3f}
wd_gravity_rate: {source: bubble/withdrawal.json#gravity.gravity_alone_rate_deg, format: .1f}
wd_plateau_rate: {source: bubble/withdrawal.json#gravity.plateau_rate_deg, format: .1f}
wd_keeps_fraction: {source: bubble/withdrawal.json#gravity.keeps_fraction, format: g}
wd_gravity_smooths: {source: bubble/withdrawal.json#gravity.gravity_smooths, style: yesno}
wd_eff_tension: {source: bubble/withdrawal.json#digest.effective_tension_finest, format: .3f}
wd_stiff_cases: {source: bubble/withdrawal.json#digest.stiff_cases}
wd_stiff_calls: {source: bubble/withdrawal.json#digest.stiff_calls, style: bold}
wd_stiff_widths: {source: bubble/withdrawal.json#digest.stiff_widths, format: .3g}
wd_stiff_plateaus: {source: bubble/withdrawal.json#digest.stiff_plateaus, format: .1f}
wd_stiff_smooth_after: {source: bubble/withdrawal.json#digest.stiff_smooth_after, format: .2f}
wd_stiff_predicted: {source: bubble/withdrawal.json#digest.stiff_predicted, format: .3g}
cl_bubble_free_pickup_stiff_verdict: {source: status/status.json#by_id.bubble-free-pickup-stiff.verdict, style: bold}
cl_bubble_free_pickup_stiff_thresholds: {source: status/status.json#by_id.bubble-free-pickup-stiff.thresholds, format: g}
cl_bubble_free_pickup_stiff_control: status/status.json#by_id.bubble-free-pickup-stiff.control_summary
imp_kink_deg: {source: "impact/summary.json#claims.bubble-impact.thresholds[bubble.thresholds.kink_deg]", format: g}
imp_smooth_fraction: {source: "impact/summary.json#claims.bubble-impact.thresholds[impact.thresholds.smooth_fraction]", format: g}
imp_kinked_fraction: {source: "impact/summary.json#claims.bubble-impact.thresholds[impact.thresholds.kinked_fraction]", format: g}
imp_blade_fraction: {source: impact/summary.json#claims.bubble-impact.measured.blade.kinked_fraction, format: .2f}
imp_blade_kinked: {source: impact/summary.json#claims.bubble-impact.measured.blade.kinked_mean_deg, format: .1f}
imp_blade_rest: {source: impact/summary.json#claims.bubble-impact.measured.blade.rest_mean_deg, format: .1f}
imp_free_fraction: {source: impact/summary.json#claims.bubble-impact.measured.free.kinked_fraction, format: .2f}
imp_free_kinked: {source: impact/summary.json#claims.bubble-impact.measured.free.kinked_mean_deg, format: .1f}
imp_smooth_before: {source: impact/summary.json#claims.bubble-impact.measured.smooth_before, style: yesno}
imp_kinked_after: {source: impact/summary.json#claims.bubble-impact.measured.kinked_after, style: yesno}
imp_call: {source: impact/summary.json#claims.bubble-impact.call, style: bold}
imp_ctrl_call: {source: impact/summary.json#claims.bubble-impact.control.call, style: bold}
imp_slack: {source: impact/summary.json#claims.impact-force.measured.slack_fraction, format: .0%}
imp_sigma_ratio: {source: impact/summary.json#claims.impact-force.measured.sigma_over_mu_speed_squared, format: .3f}
imp_force_n: impact/summary.json#claims.impact-force.measured.N
imp_by_dt: {source: impact/summary.json#claims.impact-force.measured.by_dt, format: .3f}
imp_by_n: {source: impact/summary.json#claims.impact-force.measured.by_n, format: .3f}
imp_change_dt: {source: impact/summary.json#claims.impact-force.measured.change_in_dt, format: .3f}
imp_change_n: {source: impact/summary.json#claims.impact-force.measured.change_in_n, format: .3f}
imp_reason: impact/summary.json#force.reason
imp_richardson: {source: impact/summary.json#force.richardson_in_dt, format: .4g}
imp_ratio: {source: impact/summary.json#claims.impact-force.measured.force_over_predicted, format: .3f}
imp_tol: {source: "impact/summary.json#claims.impact-force.thresholds[bubble.thresholds.force_rel_tolerance]", format: g}
imp_force_call: {source: impact/summary.json#claims.impact-force.call, style: bold}
imp_ctrl_predicted: {source: impact/summary.json#claims.impact-force.control.measured.predicted, format: .4f}
imp_force: {source: impact/summary.json#claims.impact-force.control.measured.force, format: .4f}
imp_force_ctrl_call: {source: impact/summary.json#claims.impact-force.control.call, style: bold}
status_identities: status/status.json#counts.identities
cl_am_ctrl_fraction: {source: admissibility/checks.json#claims.admissibility-maps.control.measured.pickup_admissible_fraction_where_reaction, format: .0%}
cl_am_ctrl_points: admissibility/checks.json#claims.admissibility-maps.control.measured.impact_admissible_points
cl_ka_ctrl_holds: {source: admissibility/checks.json#claims.kink-criterion-arches.control.measured.criterion_holds_everywhere, style: yesno}
cl_ka_ctrl_margin: {source: admissibility/checks.json#claims.kink-criterion-arches.control.measured.max_margin, format: .3g}
cl_ft_ctrl_ref: {source: folded_chain/claims.json#claims.fall-time.control.measured.calkin_march_fall_time, format: .6f}
cl_ft_ctrl_off: {source: folded_chain/claims.json#claims.fall-time.control.measured.rel_error_max, format: .3f}
cl_pn_ctrl_error: {source: peeling/checks.json#claims.peeling-numerics.control.measured.max_rel_error, format: .1e}
cl_pn_ctrl_lost: peeling/checks.json#claims.peeling-numerics.control.measured.not_finite
taut_angle: {source: impact/taut.json#provenance.config.scene.angle_deg, format: g}
taut_ratios: {source: impact/taut.json#provenance.config.tension_ratios, format: g}
taut_gravity: {source: impact/taut.json#provenance.config.scene.gravity, format: g}
taut_kink_deg: {source: impact/taut.json#provenance.config.thresholds.kink_deg, format: g}
taut_slack: {source: impact/taut.json#provenance.config.thresholds.slack_tension, format: g}
taut_min: {source: impact/taut.json#provenance.config.thresholds.taut_kinked_min, format: g}
taut_r: {source: impact/taut.json#finest.tension_ratio, format: g}
taut_n: impact/taut.json#finest.N
taut_kinked: {source: impact/taut.json#kinked_fraction_finest, format: .2f}
taut_slack_fraction: {source: impact/taut.json#slack_fraction_finest, format: .2f}
taut_both: {source: impact/taut.json#taut_kinked_fraction.finest, format: .2f}
taut_both_by_n: {source: impact/taut.json#taut_kinked_fraction.by_n, format: .2f}
taut_both_by_dt: {source: impact/taut.json#taut_kinked_fraction.by_dt, format: .2f}
taut_by_r: {source: impact/taut.json#taut_kinked_fraction_by_r, format: .2f}
taut_sigma_by_r: {source: impact/taut.json#taut_kinked_sigma_by_r, format: .3f}
taut_tested: {source: impact/taut.json#tension_term_tested, style: yesno}
wd_plateau_rates: {source: bubble/withdrawal.json#digest.plateau_rate_finest, format: .1f}
wd_width_rates: {source: bubble/withdrawal.json#digest.width_rate_finest, format: .3f}
wd_speed_by_dt: {source: bubble/withdrawal.json#fixed.contact_speed_over_wave_speed.by_dt, format: .3f}
wd_width_by_dt: {source: bubble/withdrawal.json#fixed.turn_width.by_dt, format: .3g}
wd_n_fixed: bubble/withdrawal.json#provenance.config.n_fixed
wd_stiff_least: {source: bubble/withdrawal.json#digest.stiff_least_width, format: .3g}
