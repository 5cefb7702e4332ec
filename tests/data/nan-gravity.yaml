folded_chain:
  gravity: .nan   # YAML spelling of NaN, as typed in a config file
