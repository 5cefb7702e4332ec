# Configuration of the replication workflow.  Every physical and numerical parameter lives here;
# the file is validated against workflow/schemas/config.schema.yaml before any job runs.
# Pick a fidelity preset with:  snakemake --cores 2 --config fidelity=draft|ci|publication

fidelity: publication

# The paper's LaTeX source, relative to the project root.
paper: ../shared/paper/singh-hanna-pickup-and-impact.tex

# Physical parameters, by scene.  Results are nondimensional (units of l, g, mu); these set the
# dimensional scale of the histories written to results/.
folded_chain:
  f_values: [0.0, 0.25, 0.5, 0.75, 1.0]   # dissipation parameter f of jump_prescription, in [0, 1]
  length: 1.0                              # chain length l (m)
  gravity: 1.0                             # |g| (m/s^2)
  mass_per_length: 1.0                     # mu (kg/m)

# Numerical parameters, by fidelity preset and scene.
fidelities:
  draft:
    folded_chain:
      route: first-integral        # default route of replicate.folded_chain.solve
      tolerance: 1.0e-6            # relative error the preset asks of every result
      n_output: 200                # uniform output times
      n_end: 50                    # extra outputs, geometric in the falling length
      y_min: 1.0e-9                # smallest falling length written (fraction of l)
      reference_dps: 20            # digits of the mpmath reference
      pareto_methods: [RK45, DOP853]
      pareto_rtols: [1.0e-4, 1.0e-8]
      pareto_f_values: [0.0, 0.5]
      pareto_repeats: 1
      benchmark_repeats: 20
  ci:
    folded_chain:
      route: first-integral
      tolerance: 1.0e-8
      n_output: 1000
      n_end: 200
      y_min: 1.0e-12
      reference_dps: 30
      pareto_methods: [RK45, DOP853, LSODA]
      pareto_rtols: [1.0e-4, 1.0e-6, 1.0e-8, 1.0e-10, 1.0e-12]
      pareto_f_values: [0.0, 0.5, 1.0]
      pareto_repeats: 3
      benchmark_repeats: 50
  publication:
    folded_chain:
      route: first-integral
      tolerance: 1.0e-10
      n_output: 2000
      n_end: 400
      y_min: 1.0e-12
      reference_dps: 40
      pareto_methods: [RK45, DOP853, LSODA, Radau]
      pareto_rtols: [1.0e-3, 1.0e-4, 1.0e-5, 1.0e-6, 1.0e-7, 1.0e-8, 1.0e-9, 1.0e-10, 1.0e-11, 1.0e-12]
      pareto_f_values: [0.0, 0.25, 0.5, 0.75, 1.0]
      pareto_repeats: 5
      benchmark_repeats: 200
