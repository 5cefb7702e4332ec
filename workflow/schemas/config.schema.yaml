$schema: "https://json-schema.org/draft/2020-12/schema"
description: Configuration of the replication workflow (config/config.yaml).
type: object
additionalProperties: false
required: [fidelity, paper, folded_chain, fidelities]

$defs:
  tolerance:
    type: number
    exclusiveMinimum: 0
    maximum: 0.1
    description: a relative error in (0, 0.1]
  folded_chain_numerics:
    type: object
    additionalProperties: false
    required: [route, tolerance, n_output, n_end, y_min, reference_dps, pareto_methods,
               pareto_rtols, pareto_f_values, pareto_repeats, benchmark_repeats]
    properties:
      route:
        type: string
        description: "a route of replicate.folded_chain.solve: first-integral, ivp:METHOD or regularized:METHOD"
        pattern: "^(first-integral|(ivp|regularized):(RK45|DOP853|LSODA|Radau))$"
      tolerance: {$ref: "#/$defs/tolerance"}
      n_output: {type: integer, minimum: 10, maximum: 1000000, description: "uniform output times, at least 10"}
      n_end: {type: integer, minimum: 0, maximum: 100000, description: "outputs near the end of the fall, 0 or more"}
      y_min:
        type: number
        exclusiveMinimum: 0
        exclusiveMaximum: 0.01
        description: smallest falling length written, as a fraction of l, in (0, 0.01)
      reference_dps: {type: integer, minimum: 17, maximum: 200, description: "mpmath digits, 17 to 200"}
      pareto_methods:
        type: array
        minItems: 1
        items: {type: string, enum: [RK45, DOP853, LSODA, Radau]}
      pareto_rtols:
        type: array
        minItems: 1
        items: {$ref: "#/$defs/tolerance"}
      pareto_f_values:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, maximum: 1, description: "dissipation parameter f in [0, 1]"}
      pareto_repeats: {type: integer, minimum: 1, maximum: 100}
      benchmark_repeats: {type: integer, minimum: 1, maximum: 10000}
  fidelity_preset:
    type: object
    additionalProperties: false
    required: [folded_chain]
    properties:
      folded_chain: {$ref: "#/$defs/folded_chain_numerics"}

properties:
  fidelity:
    type: string
    enum: [draft, ci, publication]
    description: "fidelity preset: draft, ci or publication"
  paper:
    type: string
    minLength: 1
    description: path of the paper's LaTeX source, relative to the project root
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
      length: {type: number, exclusiveMinimum: 0, description: "chain length l > 0"}
      gravity: {type: number, exclusiveMinimum: 0, description: "gravity |g| > 0"}
      mass_per_length: {type: number, exclusiveMinimum: 0, description: "mass per length mu > 0"}
  fidelities:
    type: object
    additionalProperties: false
    required: [draft, ci, publication]
    properties:
      draft: {$ref: "#/$defs/fidelity_preset"}
      ci: {$ref: "#/$defs/fidelity_preset"}
      publication: {$ref: "#/$defs/fidelity_preset"}
