# The numbers the chapters show, as MyST substitutions ({{ name }}): each names a results file and
# the value in it, in the source syntax of replicate.sources (compact: file#path.to.key, a key holding a
# dot in brackets; file.csv#column[f=0.5] or file.csv#max(column)), and how to show it: the source
# alone, or {source, format, scale, style: code | math | bold | yesno | percent}.  The long form
# (source: {json: ..., path: [...]}) is read as well.
status_claims: status/status.json#counts.claims
status_reproduced: status/status.json#counts.reproduced
status_partly: status/status.json#counts.partly
status_not: status/status.json#counts.not_reproduced
status_headlines: status/status.json#counts.headlines
status_headlines_ok: status/status.json#counts.headlines_ok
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
vibration_up_bend_by_n: {source: vibration/summary.json#up_bend_by_n, format: .2g}
vibration_up_narrowing: {source: vibration/summary.json#up_bend_narrowing, format: .2f}
vibration_down_bend_by_n: {source: vibration/summary.json#down_bend_by_n, format: .2g}
vibration_down_narrowing: {source: vibration/summary.json#down_bend_narrowing, format: .2f}
bubble_wave_ratio_by_dt: {source: bubble/summary.json#phases.free.pickup_criterion.by_dt, format: .3f}
bubble_free_impact_by_dt: {source: bubble/summary.json#phases.free.impact_jump_deg.by_dt, format: .1f}
bubble_blade_pickup_by_dt: {source: bubble/summary.json#phases.blade.pickup_jump_deg.by_dt, format: .1f}
bubble_blade_pickup_richardson: {source: bubble/summary.json#phases.blade.pickup_jump_deg.richardson, format: .3g}
bubble_error_order: {source: bubble/summary.json#blade_pickup_error_order_in_n, format: .2f}
bubble_cheapest: {source: bubble/summary.json#cheapest_within_tolerance, format: .3g}
bubble_ns_per_link: {source: bubble/summary.json#ns_per_link_step_finest, format: .0f}
bubble_wall: {source: bubble/summary.json#wall_time_s, format: .1f}
bubble_runs: bubble/summary.json#runs
lowering_predicted: {source: lowering/summary.json#predicted_critical_speed, format: .4f}
lowering_criterion_threshold: {source: lowering/summary.json#finest.criterion_threshold, format: .3f}
lowering_force_threshold: {source: lowering/summary.json#finest.force_threshold, format: .3f}
lowering_finest_n: lowering/summary.json#finest.N
lowering_thresholds: {source: lowering/summary.json#thresholds, format: .3f}
lowering_richardson: {source: lowering/summary.json#criterion_threshold_richardson, format: .3g}
lowering_rel: {source: lowering/summary.json#criterion_threshold_rel_to_predicted, scale: 100, format: .0f, style: percent}
lowering_qs_error: {source: lowering/summary.json#quasi_static_speed_error_below_threshold, scale: 100, format: .0f, style: percent}
lowering_height: {source: lowering/summary.json#provenance.config.line.height, format: g}
lowering_measure_height: {source: lowering/summary.json#provenance.config.measure_height, format: g}
lowering_frames_speed: {source: lowering/summary.json#provenance.config.frames_speed, format: g}
lowering_wall: {source: lowering/summary.json#wall_time_s, format: .1f}
vibration_amplitude: {source: vibration/summary.json#provenance.config.amplitude, format: g}
vibration_omega: {source: vibration/summary.json#provenance.config.omega, format: g}
vibration_down: {source: vibration/summary.json#parts.down, format: .3g}
vibration_up: {source: vibration/summary.json#parts.up, format: .3g}
vibration_by_n: {source: vibration/summary.json#by_n, format: .3g}
vibration_by_dt: {source: vibration/summary.json#by_dt, format: .3g}
vibration_down_change_in_n: {source: vibration/summary.json#down_jump_change_in_n, format: .2f}
vibration_down_change_in_dt: {source: vibration/summary.json#down_jump_change_in_dt, format: .2f}
vibration_down_kinked: {source: vibration/summary.json#down_kinked, style: yesno}
vibration_up_smooth: {source: vibration/summary.json#up_smooth, style: yesno}
vibration_up_call: {source: vibration/summary.json#up_contact.call, style: bold}
bubble_smooth_narrowing: {source: bubble/summary.json#provenance.config.thresholds.smooth_narrowing, format: .2f}
vibration_smooth_narrowing: {source: vibration/summary.json#provenance.config.thresholds.smooth_narrowing, format: .2f}
vibration_agree: {source: vibration/summary.json#criterion_agrees_with_force, scale: 100, format: .0f, style: percent}
vibration_finest_n: vibration/summary.json#finest.N
vibration_wall: {source: vibration/summary.json#wall_time_s, format: .1f}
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
