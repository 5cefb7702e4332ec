# Software of every rule, for `snakemake --sdm conda`.  The default run uses the project's
# virtual environment instead (README: make replicate), pinned by requirements.lock.
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -c ../../requirements.lock
      - -e ../..[workflow]
