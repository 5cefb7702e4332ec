# The numbers the chapters show, as MyST substitutions ({{ name }}): each a results file and the
# value in it (the same source syntax as config/expected_results.yaml), and how to show it
# (format, scale, style: code | math | bold | yesno | percent).
status_claims:
  source:
    json: status/status.json
    path:
    - counts
    - claims
status_reproduced:
  source:
    json: status/status.json
    path:
    - counts
    - reproduced
status_partly:
  source:
    json: status/status.json
    path:
    - counts
    - partly
status_not:
  source:
    json: status/status.json
    path:
    - counts
    - not_reproduced
status_headlines:
  source:
    json: status/status.json
    path:
    - counts
    - headlines
status_headlines_ok:
  source:
    json: status/status.json
    path:
    - counts
    - headlines_ok
fidelity:
  source:
    json: status/status.json
    path:
    - provenance
    - config
    - fidelity
  style: code
git_commit:
  source:
    json: status/status.json
    path:
    - provenance
    - git_commit
  style: code
git_dirty:
  source:
    json: status/status.json
    path:
    - provenance
    - git_dirty
numpy_version:
  source:
    json: status/status.json
    path:
    - provenance
    - versions
    - numpy
scipy_version:
  source:
    json: status/status.json
    path:
    - provenance
    - versions
    - scipy
sympy_version:
  source:
    json: status/status.json
    path:
    - provenance
    - versions
    - sympy
mpmath_version:
  source:
    json: status/status.json
    path:
    - provenance
    - versions
    - mpmath
audit_covered:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - equations_covered
audit_equations:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - n_equations
audit_prose:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - n_prose
audit_records:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - n_records
audit_holds:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - verdicts
    - holds
audit_holds_if:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - verdicts
    - holds-if
audit_fails:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - verdicts
    - fails
audit_definitions:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - verdicts
    - definition
audit_errors:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - verdicts
    - error
audit_unchecked:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - unchecked
  style: code
audit_fail_labels:
  source:
    json: symbolic/audit.json
    path:
    - summary
    - fails
  style: code
audit_seconds:
  source:
    json: symbolic/audit.json
    path:
    - provenance
    - wall_time_s
  format: .1f
mutants_killed:
  source:
    json: symbolic/mutations.json
    path:
    - n_killed
mutants:
  source:
    json: symbolic/mutations.json
    path:
    - n_mutants
kill_rate:
  source:
    json: symbolic/mutations.json
    path:
    - kill_rate
  scale: 100
  format: .1f
  style: percent
mutated_formulas:
  source:
    json: symbolic/mutations.json
    path:
    - n_formulas
mutants_unreadable:
  source:
    json: symbolic/mutations.json
    path:
    - n_errors
mutants_crashed:
  source:
    json: symbolic/mutations.json
    path:
    - n_crashes
mutation_seconds:
  source:
    json: symbolic/mutations.json
    path:
    - provenance
    - wall_time_s
  format: .0f
fall_time_curve_error:
  source:
    csv: folded_chain/fall_time_vs_f.csv
    column: rel_error_vs_mpmath
    reduce: max
  format: .1e
history_error_max:
  source:
    csv: folded_chain/summary.csv
    column: history_error
    reduce: max
  format: .1e
default_route:
  source:
    json: folded_chain/pareto_choice.json
    path:
    - default_route
  style: code
default_is_cheapest:
  source:
    json: folded_chain/pareto_choice.json
    path:
    - default_is_cheapest
  style: yesno
bench_min_outputs:
  source:
    json: benchmarks/folded_chain.json
    path:
    - target
    - min_outputs
bench_max_error:
  source:
    json: benchmarks/folded_chain.json
    path:
    - target
    - max_error
  format: g
bench_max_ms:
  source:
    json: benchmarks/folded_chain.json
    path:
    - target
    - max_time_s
  scale: 1000
  format: g
bench_met:
  source:
    json: benchmarks/folded_chain.json
    path:
    - meets_target
  style: yesno
bench_worst_ms:
  source:
    json: benchmarks/folded_chain.json
    path:
    - worst_median_s
  scale: 1000
  format: .2f
bench_worst_error:
  source:
    json: benchmarks/folded_chain.json
    path:
    - worst_error
  format: .1e
bench_platform:
  source:
    json: benchmarks/folded_chain.json
    path:
    - provenance
    - platform
  style: code
peel_max_error:
  source:
    json: peeling/checks.json
    path:
    - max_rel_error
  format: .1e
peel_small_angle:
  source:
    json: peeling/checks.json
    path:
    - small_angle_coefficient
  format: .15g
peel_force_at_pi:
  source:
    json: peeling/checks.json
    path:
    - force_at_pi
  format: g
peel_sigma_plus:
  source:
    json: peeling/checks.json
    path:
    - derivation
    - sigma_plus_inertial
  style: code
peel_derived_law:
  source:
    json: peeling/checks.json
    path:
    - derived_equals_law_with_inertia
  style: yesno
peel_quasi_static:
  source:
    json: peeling/checks.json
    path:
    - quasi_static_equals_rivlin_kendall
  style: yesno
kendall_root:
  source:
    json: peeling/checks.json
    path:
    - derivation
    - kendall_root
  style: code
kendall_limit:
  source:
    json: peeling/checks.json
    path:
    - derivation
    - kendall_inextensible_limit
  style: code
kendall_tends:
  source:
    json: peeling/checks.json
    path:
    - kendall_tends_to_rivlin
  style: yesno
arches:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - arches
arch_heights:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - heights
arch_speeds:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - flow_speeds
arch_angle_min:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - contact_angle_range_deg
    - 0
  format: .1f
arch_angle_max:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - contact_angle_range_deg
    - 1
  format: .1f
arch_criterion_holds:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - criterion_holds_everywhere
  style: yesno
arch_min_ratio:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - min_ratio
  format: .6f
arch_catenary_error:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - catenary_error_max
  format: .1e
arch_closed_form_error:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - closed_form_ratio_rel_error_max
  format: .1e
arch_seconds:
  source:
    json: admissibility/checks.json
    path:
    - catenary
    - wall_time_s
  format: .2f
lowering_critical:
  source:
    json: admissibility/checks.json
    path:
    - lowering
    - critical_speed_at_a_over_h_1
  format: .6f
lowering_agreement:
  source:
    json: admissibility/checks.json
    path:
    - lowering
    - closed_form_vs_geometry_rel_error_max
  format: .0e
lowering_max:
  source:
    json: admissibility/checks.json
    path:
    - lowering
    - max_critical_speed
  format: .4f
lowering_can_fail:
  source:
    json: admissibility/checks.json
    path:
    - lowering
    - criterion_can_fail
  style: yesno
hanging_order_n:
  source:
    json: chain_validation/summary.json
    path:
    - hanging
    - order_in_n
  format: .2f
hanging_finest_n:
  source:
    json: chain_validation/summary.json
    path:
    - hanging
    - finest_n_rel_error
  format: .1e
hanging_order_dt:
  source:
    json: chain_validation/summary.json
    path:
    - hanging
    - order_in_dt
  format: .2f
hanging_finest_dt:
  source:
    json: chain_validation/summary.json
    path:
    - hanging
    - finest_dt_rel_error
  format: .1e
falling_order_n:
  source:
    json: chain_validation/summary.json
    path:
    - falling
    - order_in_n
  format: .2f
falling_order_force:
  source:
    json: chain_validation/summary.json
    path:
    - falling
    - order_in_n_force_ratio
  format: .2f
force_ratio_finest:
  source:
    json: chain_validation/summary.json
    path:
    - falling
    - force_ratio_finest
  format: .5f
force_ratio_extrapolated:
  source:
    json: chain_validation/summary.json
    path:
    - falling
    - force_ratio_extrapolated
  format: .7f
force_ratio_extrapolation_error:
  source:
    json: chain_validation/summary.json
    path:
    - falling
    - force_ratio_extrapolation_error
  format: .0e
falling_order_dt:
  source:
    json: chain_validation/summary.json
    path:
    - falling
    - order_in_dt
  format: .2f
falling_vs_discrete:
  source:
    json: chain_validation/summary.json
    path:
    - falling
    - impulse_error_vs_discrete_max
  format: .1e
energy_order_dt:
  source:
    json: chain_validation/summary.json
    path:
    - energy
    - order_in_dt
  format: .2f
energy_max_error:
  source:
    json: chain_validation/summary.json
    path:
    - energy
    - max_rel_energy_error
  format: .1e
energy_drift:
  source:
    json: chain_validation/summary.json
    path:
    - energy
    - drift
  format: .1e
energy_steps:
  source:
    json: chain_validation/summary.json
    path:
    - energy
    - steps
energy_dt:
  source:
    json: chain_validation/summary.json
    path:
    - energy
    - dt
  format: g
energy_links:
  source:
    json: chain_validation/summary.json
    path:
    - energy
    - n_links
energy_length_error:
  source:
    json: chain_validation/summary.json
    path:
    - energy
    - length_error
  format: .1e
heap_order_n:
  source:
    json: chain_validation/summary.json
    path:
    - driven
    - order_in_n
  format: .2f
heap_finest_n:
  source:
    json: chain_validation/summary.json
    path:
    - driven
    - finest_n_rel_error
  format: .1e
heap_order_dt:
  source:
    json: chain_validation/summary.json
    path:
    - driven
    - order_in_dt
  format: .2f
pulled_tension:
  source:
    json: chain_validation/summary.json
    path:
    - driven
    - pulled
    - max_tension
  format: .1e
pulled_height:
  source:
    json: chain_validation/summary.json
    path:
    - driven
    - pulled
    - max_height
  format: .1e
pulled_speed_error:
  source:
    json: chain_validation/summary.json
    path:
    - driven
    - pulled
    - speed_error
  format: .1e
worst_length_error:
  source:
    json: chain_validation/summary.json
    path:
    - worst_length_error
  format: .1e
cost_exponents:
  source:
    json: benchmarks/chain.json
    path:
    - cost_exponent
  format: .3f
cost_linear:
  source:
    json: benchmarks/chain.json
    path:
    - linear
  style: yesno
target_ns_per_link:
  source:
    json: benchmarks/chain.json
    path:
    - targets
    - floor_1000_ns_per_link_step_max
  format: g
measured_ns_per_link:
  source:
    json: benchmarks/chain.json
    path:
    - floor_1000_ns_per_link_step
  format: .1f
target_us_10:
  source:
    json: benchmarks/chain.json
    path:
    - targets
    - floor_10_us_per_step_max
  format: g
measured_us_10:
  source:
    json: benchmarks/chain.json
    path:
    - floor_10_us_per_step
  format: .2f
cost_targets_met:
  source:
    json: benchmarks/chain.json
    path:
    - meets_targets
  style: yesno
continuum_t09_f0:
  source: {json: folded_discrete/summary.json, path: [continuum_f0]}
  format: .6f
continuum_t09_f1:
  source: {json: folded_discrete/summary.json, path: [continuum_f1]}
  format: .6f
folded_discrete_runs:
  source: {json: folded_discrete/summary.json, path: [runs]}
folded_discrete_failed:
  source: {json: folded_discrete/summary.json, path: [failed_runs]}
rattle_finest:
  source: {json: folded_discrete/summary.json, path: [finest, rattle]}
  format: .4g
moreau_finest:
  source: {json: folded_discrete/summary.json, path: [finest, moreau]}
  format: .4g
f_effective_order:
  source: {json: folded_discrete/summary.json, path: [f_effective_order_in_n]}
  format: .2f
peers_agreement:
  source: {json: benchmarks/peers.json, path: [mujoco_rk4_vs_rattle_rel_diff]}
  format: .1e
peers_n:
  source: {json: benchmarks/peers.json, path: [N]}
peers_speedup:
  source: {json: benchmarks/peers.json, path: [speedup_at_largest_N]}
  format: .0f
peers_cheapest:
  source: {json: benchmarks/peers.json, path: [cheapest]}
  format: .3g
peers_meets:
  source: {json: benchmarks/peers.json, path: [meets_target]}
  style: yesno
# ---- the contact scenes: the bubble, lowering and vibrated touchdown
bubble_blade_radius:
  source: {json: bubble/summary.json, path: [provenance, config, scene, blade_radius]}
  format: g
bubble_protrusion:
  source: {json: bubble/summary.json, path: [provenance, config, scene, blade_protrusion]}
  format: g
bubble_back_tension:
  source: {json: bubble/summary.json, path: [provenance, config, scene, back_tension]}
  format: g
bubble_window:
  source: {json: bubble/summary.json, path: [provenance, config, scene, window]}
  format: g
bubble_blade_window:
  source: {json: bubble/summary.json, path: [provenance, config, scene, blade_window]}
  format: g
bubble_free_window:
  source: {json: bubble/summary.json, path: [provenance, config, scene, free_window]}
  format: g
bubble_t_withdraw:
  source: {json: bubble/summary.json, path: [provenance, config, scene, t_withdraw]}
  format: g
bubble_smooth_deg:
  source: {json: bubble/summary.json, path: [provenance, config, thresholds, smooth_deg]}
  format: g
bubble_kink_deg:
  source: {json: bubble/summary.json, path: [provenance, config, thresholds, kink_deg]}
  format: g
bubble_flank:
  source: {json: bubble/summary.json, path: [flank_angle_deg]}
  format: .2f
bubble_blade_pickup_by_n:
  source: {json: bubble/summary.json, path: [phases, blade, pickup_jump_deg, by_n]}
  format: .1f
bubble_free_pickup_by_n:
  source: {json: bubble/summary.json, path: [phases, free, pickup_jump_deg, by_n]}
  format: .1f
bubble_blade_impact_by_n:
  source: {json: bubble/summary.json, path: [phases, blade, impact_jump_deg, by_n]}
  format: .1f
bubble_free_impact_by_n:
  source: {json: bubble/summary.json, path: [phases, free, impact_jump_deg, by_n]}
  format: .1f
bubble_blade_pickup_call:
  source: {json: bubble/summary.json, path: [phases, blade, pickup_contact, call]}
  style: bold
bubble_free_pickup_call:
  source: {json: bubble/summary.json, path: [phases, free, pickup_contact, call]}
  style: bold
bubble_blade_impact_call:
  source: {json: bubble/summary.json, path: [phases, blade, impact_contact, call]}
  style: bold
bubble_free_impact_call:
  source: {json: bubble/summary.json, path: [phases, free, impact_contact, call]}
  style: bold
bubble_blade_pickup_error:
  source: {json: bubble/summary.json, path: [blade_pickup_error_finest_deg]}
  format: .1f
bubble_blade_pickup_floor:
  source: {json: bubble/summary.json, path: [phases, blade, pickup_force, finest]}
  format: .1e
bubble_free_pickup_floor:
  source: {json: bubble/summary.json, path: [phases, free, pickup_force, finest]}
  format: .1e
bubble_force_ratio_by_n:
  source: {json: bubble/summary.json, path: [phases, free, impact_force_over_predicted, by_n]}
  format: .2f
bubble_wave_ratio_by_n:
  source: {json: bubble/summary.json, path: [phases, free, pickup_criterion, by_n]}
  format: .3f
bubble_free_over_blade_by_n:
  source: {json: bubble/summary.json, path: [free_pickup_jump_over_blade_by_n]}
  format: .2f
bubble_carries_blade_kink:
  source: {json: bubble/summary.json, path: [free_pickup_carries_blade_kink]}
  style: yesno
bubble_carried_tolerance:
  source: {json: bubble/summary.json, path: [provenance, config, thresholds, carried_kink_rel_tolerance]}
  format: .2f
bubble_free_impact_change_in_n:
  source: {json: bubble/summary.json, path: [phases, free, impact_jump_deg, change_in_n]}
  format: .1f
bubble_free_impact_change_in_dt:
  source: {json: bubble/summary.json, path: [phases, free, impact_jump_deg, change_in_dt]}
  format: .1f
bubble_force_ratio_change_in_n:
  source: {json: bubble/summary.json, path: [phases, free, impact_force_over_predicted, change_in_n]}
  format: .3f
bubble_force_ratio_change_in_dt:
  source: {json: bubble/summary.json, path: [phases, free, impact_force_over_predicted, change_in_dt]}
  format: .3f
bubble_wave_ratio_change_in_n:
  source: {json: bubble/summary.json, path: [phases, free, pickup_criterion, change_in_n]}
  format: .3f
bubble_blade_pickup_bend_by_n:
  source: {json: bubble/summary.json, path: [phases, blade, pickup_bend, by_n]}
  format: .2g
bubble_blade_pickup_narrowing:
  source: {json: bubble/summary.json, path: [phases, blade, pickup_bend, narrowing]}
  format: .2f
bubble_free_pickup_bend_by_n:
  source: {json: bubble/summary.json, path: [phases, free, pickup_bend, by_n]}
  format: .2g
bubble_free_pickup_narrowing:
  source: {json: bubble/summary.json, path: [phases, free, pickup_bend, narrowing]}
  format: .2f
bubble_blade_impact_bend_by_n:
  source: {json: bubble/summary.json, path: [phases, blade, impact_bend, by_n]}
  format: .2g
bubble_blade_impact_narrowing:
  source: {json: bubble/summary.json, path: [phases, blade, impact_bend, narrowing]}
  format: .2f
bubble_free_impact_bend_by_n:
  source: {json: bubble/summary.json, path: [phases, free, impact_bend, by_n]}
  format: .2g
bubble_free_impact_narrowing:
  source: {json: bubble/summary.json, path: [phases, free, impact_bend, narrowing]}
  format: .2f
vibration_up_bend_by_n:
  source: {json: vibration/summary.json, path: [up_bend_by_n]}
  format: .2g
vibration_up_narrowing:
  source: {json: vibration/summary.json, path: [up_bend_narrowing]}
  format: .2f
vibration_down_bend_by_n:
  source: {json: vibration/summary.json, path: [down_bend_by_n]}
  format: .2g
vibration_down_narrowing:
  source: {json: vibration/summary.json, path: [down_bend_narrowing]}
  format: .2f
bubble_wave_ratio_by_dt:
  source: {json: bubble/summary.json, path: [phases, free, pickup_criterion, by_dt]}
  format: .3f
bubble_free_impact_by_dt:
  source: {json: bubble/summary.json, path: [phases, free, impact_jump_deg, by_dt]}
  format: .1f
bubble_blade_pickup_by_dt:
  source: {json: bubble/summary.json, path: [phases, blade, pickup_jump_deg, by_dt]}
  format: .1f
bubble_blade_pickup_richardson:
  source: {json: bubble/summary.json, path: [phases, blade, pickup_jump_deg, richardson]}
  format: .3g
bubble_error_order:
  source: {json: bubble/summary.json, path: [blade_pickup_error_order_in_n]}
  format: .2f
bubble_cheapest:
  source: {json: bubble/summary.json, path: [cheapest_within_tolerance]}
  format: .3g
bubble_ns_per_link:
  source: {json: bubble/summary.json, path: [ns_per_link_step_finest]}
  format: .0f
bubble_wall:
  source: {json: bubble/summary.json, path: [wall_time_s]}
  format: .1f
bubble_runs:
  source: {json: bubble/summary.json, path: [runs]}
lowering_predicted:
  source: {json: lowering/summary.json, path: [predicted_critical_speed]}
  format: .4f
lowering_criterion_threshold:
  source: {json: lowering/summary.json, path: [finest, criterion_threshold]}
  format: .3f
lowering_force_threshold:
  source: {json: lowering/summary.json, path: [finest, force_threshold]}
  format: .3f
lowering_finest_n:
  source: {json: lowering/summary.json, path: [finest, N]}
lowering_thresholds:
  source: {json: lowering/summary.json, path: [thresholds]}
  format: .3f
lowering_richardson:
  source: {json: lowering/summary.json, path: [criterion_threshold_richardson]}
  format: .3g
lowering_rel:
  scale: 100
  format: .0f
  source: {json: lowering/summary.json, path: [criterion_threshold_rel_to_predicted]}
  style: percent
lowering_qs_error:
  scale: 100
  format: .0f
  source: {json: lowering/summary.json, path: [quasi_static_speed_error_below_threshold]}
  style: percent
lowering_height:
  source: {json: lowering/summary.json, path: [provenance, config, line, height]}
  format: g
lowering_measure_height:
  source: {json: lowering/summary.json, path: [provenance, config, measure_height]}
  format: g
lowering_frames_speed:
  source: {json: lowering/summary.json, path: [provenance, config, frames_speed]}
  format: g
lowering_wall:
  source: {json: lowering/summary.json, path: [wall_time_s]}
  format: .1f
vibration_amplitude:
  source: {json: vibration/summary.json, path: [provenance, config, amplitude]}
  format: g
vibration_omega:
  source: {json: vibration/summary.json, path: [provenance, config, omega]}
  format: g
vibration_down:
  source: {json: vibration/summary.json, path: [parts, down]}
  format: .3g
vibration_up:
  source: {json: vibration/summary.json, path: [parts, up]}
  format: .3g
vibration_by_n:
  source: {json: vibration/summary.json, path: [by_n]}
  format: .3g
vibration_by_dt:
  source: {json: vibration/summary.json, path: [by_dt]}
  format: .3g
vibration_down_change_in_n:
  source: {json: vibration/summary.json, path: [down_jump_change_in_n]}
  format: .2f
vibration_down_change_in_dt:
  source: {json: vibration/summary.json, path: [down_jump_change_in_dt]}
  format: .2f
vibration_down_kinked:
  source: {json: vibration/summary.json, path: [down_kinked]}
  style: yesno
vibration_up_smooth:
  source: {json: vibration/summary.json, path: [up_smooth]}
  style: yesno
vibration_up_call:
  source: {json: vibration/summary.json, path: [up_contact, call]}
  style: bold
bubble_smooth_narrowing:
  source: {json: bubble/summary.json, path: [provenance, config, thresholds, smooth_narrowing]}
  format: .2f
vibration_smooth_narrowing:
  source: {json: vibration/summary.json, path: [provenance, config, thresholds, smooth_narrowing]}
  format: .2f
vibration_agree:
  scale: 100
  format: .0f
  source: {json: vibration/summary.json, path: [criterion_agrees_with_force]}
  style: percent
vibration_finest_n:
  source: {json: vibration/summary.json, path: [finest, N]}
vibration_wall:
  source: {json: vibration/summary.json, path: [wall_time_s]}
  format: .1f
pickup_order_rattle:
  source: {json: chain_validation/summary.json, path: [pickup, order_in_dt, rattle]}
  format: .2f
pickup_order_moreau:
  source: {json: chain_validation/summary.json, path: [pickup, order_in_dt, moreau]}
  format: .2f
pickup_fit_rattle:
  source: {json: chain_validation/summary.json, path: [pickup, order_fit, rattle]}
  format: .2f
pickup_fit_moreau:
  source: {json: chain_validation/summary.json, path: [pickup, order_fit, moreau]}
  format: .2f
pickup_schemes_agree:
  source: {json: chain_validation/summary.json, path: [pickup, rattle_vs_moreau]}
  format: .1e
pickup_finest_moreau:
  source: {json: chain_validation/summary.json, path: [pickup, moreau_finest_error]}
  format: .1e
pickup_finest_rattle:
  source: {json: chain_validation/summary.json, path: [pickup, rattle_finest_error]}
  format: .1e
pickup_energy_fit_rattle:
  source: {json: chain_validation/summary.json, path: [pickup, energy_order_fit, rattle]}
  format: .2f
pickup_energy_fit_moreau:
  source: {json: chain_validation/summary.json, path: [pickup, energy_order_fit, moreau]}
  format: .2f
pickup_energy_finest_rattle:
  source: {json: chain_validation/summary.json, path: [pickup, rattle_finest_energy_error]}
  format: .1e
pickup_energy_finest_moreau:
  source: {json: chain_validation/summary.json, path: [pickup, moreau_finest_energy_error]}
  format: .1e
pickup_energy_on_floor:
  source: {json: chain_validation/summary.json, path: [pickup, energy_nodes_on_floor_at_end]}
  format: d
pickup_energy_load:
  source: {json: chain_validation/summary.json, path: [pickup, energy_load]}
  format: .2f
continuum_support_f0:
  source: {json: folded_discrete/summary.json, path: [continuum_support_f0]}
  format: .4f
support_finest_rattle:
  source: {json: folded_discrete/summary.json, path: [finest, rattle, support_rel_diff_f0]}
  format: .1e
support_finest_moreau:
  source: {json: folded_discrete/summary.json, path: [finest, moreau, support_rel_diff_f0]}
  format: .1e
ms_speeds:
  source: {json: bubble/characteristics.json, path: [derivations, characteristic_speeds]}
  style: math
ms_invariants_hold:
  source: {json: bubble/characteristics.json, path: [derivations, riemann_invariants_transported]}
  style: yesno
ms_dalembert_holds:
  source: {json: bubble/characteristics.json, path: [derivations, dalembert_solves]}
  style: yesno
ms_modified_holds:
  source: {json: bubble/characteristics.json, path: [derivations, momentum_jump_modified_holds]}
  style: yesno
ms_basis_holds:
  source: {json: bubble/characteristics.json, path: [derivations, momentum_jump_basis_holds]}
  style: yesno
ms_energy_holds:
  source: {json: bubble/characteristics.json, path: [derivations, energy_measure_final_holds]}
  style: yesno
ms_free_speeds:
  source: {json: bubble/characteristics.json, path: [derivations, free_kink_speeds]}
  style: math
ms_free_tension_continuous:
  source: {json: bubble/characteristics.json, path: [derivations, free_kink_tension_continuous]}
  style: yesno
ms_free_energy_zero:
  source: {json: bubble/characteristics.json, path: [derivations, free_kink_energy_zero]}
  style: yesno
ms_rate_holds:
  source: {json: bubble/characteristics.json, path: [derivations, kink_angle_rate_holds]}
  style: yesno
ms_blade_speed:
  source: {json: bubble/characteristics.json, path: [blade_speed_finest]}
  format: .3f
ms_wave_at_release:
  source: {json: bubble/characteristics.json, path: [wave_speed_at_release_finest]}
  format: .3f
ms_split_flank:
  source: {json: bubble/characteristics.json, path: [release_split_finest, flank, free_angle_deg]}
  format: .1f
ms_split_measured:
  source: {json: bubble/characteristics.json, path: [release_split_finest, measured, free_angle_deg]}
  format: .1f
ms_split_back_flank:
  source: {json: bubble/characteristics.json, path: [release_split_finest, flank, back_angle_deg]}
  format: .1f
ms_withdraw_time:
  source: {json: bubble/characteristics.json, path: [withdraw_time]}
  format: .3g
ms_fan_width:
  source: {json: bubble/characteristics.json, path: [release_fan_width]}
  format: .4f
ms_bend_by_n:
  source: {json: bubble/characteristics.json, path: [free_pickup_bend, by_n]}
  format: .4f
ms_sigma_ratio_by_n:
  source: {json: bubble/characteristics.json, path: [sigma_over_predicted, by_n]}
  format: .3f
ms_tolerance:
  source: {json: bubble/characteristics.json, path: [tolerance]}
  format: .2f
ms_tension_continuous:
  source: {json: bubble/characteristics.json, path: [tension_continuous_finest]}
  style: yesno
ms_sdot_measured_by_n:
  source: {json: bubble/characteristics.json, path: [sdot_measured, by_n]}
  format: .3f
ms_sdot_predicted_by_n:
  source: {json: bubble/characteristics.json, path: [sdot_predicted, by_n]}
  format: .3f
ms_sdot_ratio_by_n:
  source: {json: bubble/characteristics.json, path: [sdot_over_predicted, by_n]}
  format: .3f
ms_sdot_ratio_by_dt:
  source: {json: bubble/characteristics.json, path: [sdot_over_predicted, by_dt]}
  format: .3f
ms_sdot_airborne_by_n:
  source: {json: bubble/characteristics.json, path: [sdot_over_airborne_wave, by_n]}
  format: .3f
ms_lab_measured_by_n:
  source: {json: bubble/characteristics.json, path: [lab_speed_measured, by_n]}
  format: .3f
ms_lab_predicted_by_n:
  source: {json: bubble/characteristics.json, path: [lab_speed_predicted, by_n]}
  format: .3f
ms_deficit_orders:
  source: {json: bubble/characteristics.json, path: [speed_deficit_local_orders]}
  format: .2f
ms_speed_extrapolated:
  source: {json: bubble/characteristics.json, path: [speed_extrapolated]}
  format: .3f
ms_on_characteristic:
  source: {json: bubble/characteristics.json, path: [speed_on_characteristic_finest]}
  style: yesno
ms_tends:
  source: {json: bubble/characteristics.json, path: [speed_tends_to_characteristic]}
  style: yesno
ms_gravity_alone_by_n:
  source: {json: bubble/characteristics.json, path: [theta_change_gravity_alone_deg, by_n]}
  format: .1f
ms_acc_by_n:
  source: {json: bubble/characteristics.json, path: [contact_acceleration, by_n]}
  format: .2f
ms_theta_predicted_by_n:
  source: {json: bubble/characteristics.json, path: [theta_change_predicted_deg, by_n]}
  format: .1f
ms_theta_measured_by_n:
  source: {json: bubble/characteristics.json, path: [theta_change_measured_deg, by_n]}
  format: .1f
ms_free_angle_by_n:
  source: {json: bubble/characteristics.json, path: [free_angle_deg, by_n]}
  format: .1f
ms_keeps:
  source: {json: bubble/characteristics.json, path: [acceleration_keeps_kink]}
  style: yesno
ms_sdot_ratio_change_in_dt:
  source: {json: bubble/characteristics.json, path: [sdot_over_predicted, change_in_dt]}
  format: .3f
ms_blade_effective_tension:
  source: {json: bubble/characteristics.json, path: [blade_effective_tension_finest]}
  format: .2f
ms_angle_band:
  source: {json: bubble/characteristics.json, path: [angle_band]}
  format: .3f
ms_free_window_angle_by_n:
  source: {json: bubble/characteristics.json, path: [free_window_angle_deg, by_n]}
  format: .1f
ms_theta_error:
  source: {json: bubble/characteristics.json, path: [theta_change_error_deg]}
  format: .1f
ms_law_explains:
  source: {json: bubble/characteristics.json, path: [transport_law_explains_kept_angle]}
  style: yesno
ms_keeps_fraction:
  source: {json: bubble/characteristics.json, path: [keeps_fraction]}
  format: .2f
ms_law_fraction:
  source: {json: bubble/characteristics.json, path: [law_fraction]}
  format: .2f
gap_rigid_speed:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, rigid_fold_speed_squared]}
  style: code
gap_rigid_offset:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, rigid_fold_offset_worst]}
  format: .1e
gap_release_pull:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, release_pull]}
  style: code
gap_pull_gap:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, release_pull_check, gap]}
  format: g
gap_pull_continuum:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, release_pull_check, continuum]}
  format: .5f
gap_pull_discrete:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, release_pull_check, extrapolated]}
  format: .5f
gap_pull_difference:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, release_pull_check, relative_difference]}
  format: .1e
gap_predicted_order:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, predicted_order]}
  format: g
gap_predicted_coefficient:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, predicted_coefficient_small_gap]}
  format: .4f
gap_fit_a:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit, a]}
  format: .3f
gap_fit_a_error:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit, a_error]}
  format: .3f
gap_fit_p:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit, p]}
  format: .3f
gap_fit_p_error:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit, p_error]}
  format: .3f
gap_fit_gaps:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit, gaps]}
  format: g
gap_order_tolerance:
  source: {json: folded_discrete/summary.json, path: [finite_gap, order_tolerance]}
  format: g
gap_order_agrees:
  source: {json: folded_discrete/summary.json, path: [finite_gap, order_agrees]}
  style: bold
gap_dt_check:
  source: {json: folded_discrete/summary.json, path: [finite_gap, dt_check, t09_difference]}
  format: .1e
gap_dt_check_n:
  source: {json: folded_discrete/summary.json, path: [finite_gap, dt_check, N]}
  format: d
gap_dt_check_gap:
  source: {json: folded_discrete/summary.json, path: [finite_gap, dt_check, gap]}
  format: g
gap_runs:
  source: {json: folded_discrete/summary.json, path: [finite_gap, runs]}
  format: d
gap_wall:
  source: {json: folded_discrete/summary.json, path: [finite_gap, wall_time_s]}
  format: .0f
gap_order_excess:
  source: {json: folded_discrete/summary.json, path: [finite_gap, order_excess]}
  format: .2f
gap_estimate_ratio:
  source: {json: folded_discrete/summary.json, path: [finite_gap, estimate_over_measured]}
  format: .2f
gap_next_order:
  source: {json: folded_discrete/summary.json, path: [finite_gap, derived, next_order]}
  format: g
gap_two_coefficients:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit_derived_orders, coefficients]}
  format: .4f
gap_two_errors:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit_derived_orders, errors]}
  format: .4f
gap_two_chi2:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit_derived_orders, chi2_per_dof]}
  format: .2g
gap_alt_chi2:
  source: {json: folded_discrete/summary.json, path: [finite_gap, fit_without_leading_order, chi2_per_dof]}
  format: .2g
gap_leading_supported:
  source: {json: folded_discrete/summary.json, path: [finite_gap, leading_order_supported]}
  style: bold
