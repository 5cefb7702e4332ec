format: jb-book
root: intro
chapters:
  - file: status
  - file: audit
  - file: sec2_governing
  - file: sec3_invariance
  - file: sec4_compatibility
  - file: sec5_conserving
  - file: sec6_admissibility
  - file: sec7_discussion
  - file: appA_clausius_duhem
  - file: appB_folded_chain
  - file: appC_peeling
  - file: appD_pile
  - file: discrete_chain
  - file: contact_scenes
  - file: bubble_characteristics
  - file: impact
