# Headline results and their expected values, checked by `replicate check` in CI.
# A result that drifts outside its tolerance fails CI.  Values are exact where an exact answer
# exists (closed forms), otherwise the value this replication measured when it was accepted.
# tolerance: {rel: x} relative, {abs: x} absolute, {max: x} an upper bound, or omitted (exact).
- id: audit-equations-covered
  source: {json: symbolic/audit.json, path: [summary, equations_covered]}
  expected: 53
- id: audit-fails
  source: {json: symbolic/audit.json, path: [summary, fails]}
  expected: [prose:impact_speed_in_kink_criterion, prose:steady_catenary_tension]
- id: fall-time-f0
  description: Calkin & March fall time, sqrt(l/(4g)) B(3/4, 1/2)
  source: {csv: folded_chain/summary.csv, where: {f: 0.0}, column: fall_time}
  expected: 1.19814023473559220744
  tolerance: {rel: 1.0e-10}
- id: fall-time-f0.5
  source: {csv: folded_chain/summary.csv, where: {f: 0.5}, column: fall_time}
  expected: 1.2935547796148952
  tolerance: {rel: 1.0e-10}
- id: fall-time-f1
  description: free fall, sqrt(2 l/g)
  source: {csv: folded_chain/summary.csv, where: {f: 1.0}, column: fall_time}
  expected: 1.41421356237309504880
  tolerance: {rel: 1.0e-10}
- id: fall-time-error-max
  source: {csv: folded_chain/summary.csv, column: fall_time_rel_error, reduce: max}
  expected: 0.0
  tolerance: {max: 1.0e-10}
- id: fall-time-quadrature-check-max
  source: {csv: folded_chain/summary.csv, column: fall_time_quadrature_rel_error, reduce: max}
  expected: 0.0
  tolerance: {max: 1.0e-12}
- id: history-error-max
  source: {csv: folded_chain/summary.csv, column: history_error, reduce: max}
  expected: 0.0
  tolerance: {max: 1.0e-10}
- id: ode-cross-check-fall-time-max
  source: {csv: folded_chain/summary.csv, column: ode_fall_time_rel_error, reduce: max}
  expected: 0.0
  tolerance: {max: 1.0e-10}
- id: calkin-march-error
  source: {csv: folded_chain/summary.csv, where: {f: 0.0}, column: calkin_march_error}
  expected: 0.0
  tolerance: {max: 1.0e-12}
- id: free-fall-error
  source: {csv: folded_chain/summary.csv, where: {f: 1.0}, column: free_fall_error}
  expected: 0.0
  tolerance: {max: 1.0e-12}
- id: energy-residual-max
  source: {csv: folded_chain/summary.csv, column: energy_residual_max, reduce: max}
  expected: 0.0
  tolerance: {max: 1.0e-12}
- id: energy-budget-residual-max
  source: {csv: folded_chain/summary.csv, column: energy_budget_residual_max, reduce: max}
  expected: 0.0
  tolerance: {max: 1.0e-12}
- id: speed-exponent-f0
  description: tip speed ~ (l - x)^((f - 1)/2) at the end of the fall
  source: {csv: folded_chain/summary.csv, where: {f: 0.0}, column: speed_exponent}
  expected: -0.5
  tolerance: {abs: 1.0e-3}
