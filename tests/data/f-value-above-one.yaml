folded_chain:
  f_values: [0.0, 2.0]
