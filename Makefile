# The two commands of the README:
#   make replicate   install the pinned environment, rerun every result, build the book
#   make test        install the pinned environment, run the unit tests
PYTHON ?= python3
VENV ?= .venv
FIDELITY ?= publication
CORES ?= 2
ARGS ?=  # more snakemake options, e.g. ARGS=--rerun-incomplete (README: if a run stops)
BIN := $(VENV)/bin
# sympy's simplify takes paths that follow Python's string hashing (and sympy's own random generator,
# which each audit check seeds by its label): one fixed seed makes the audit's and the tests' run the
# same on every rerun; a run without it is still bounded: each check stops at its CPU budget,
# audit_check_budget_s
export PYTHONHASHSEED := 0
STAMP := $(VENV)/.installed

.PHONY: replicate test install lint lock clean cores

replicate: cores $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --config fidelity=$(FIDELITY) $(ARGS)
	@echo "book: results/book/html/index.html"

# The unit and property tests, and the workflow's dry runs and lint.  The tests of a finished run
# (its logs, provenance, book and reruns) read REPLICATE_RUN, a project folder where `make replicate`
# has just run, at REPLICATE_RUN_FIDELITY; .ci/run sets both, and without them they are skipped.
# The tests run on CORES processes (pytest-xdist); one computes the audit, another the dry runs.
test: cores $(STAMP)
	$(BIN)/python -m pytest -n $(CORES)

cores:  # --cores 0 would wait forever at "Select jobs to execute"
	@if ! { case "$(CORES)" in ''|*[!0-9]*) false;; esac && [ "$(CORES)" -ge 1 ]; }; then \
	  echo "CORES=$(CORES): give a whole number of cores of at least 1, e.g. make replicate CORES=2" >&2; exit 2; fi

install: $(STAMP)

# pip brings the pinned uv, which installs the pinned packages: the same versions as pip would, in a
# fraction of the time (parallel downloads and bytecode compilation).  The bytecode is compiled at
# install, as pip does: where PYTHONDONTWRITEBYTECODE is set, every job would otherwise compile
# each module it imports anew (seconds of CPU per job).
$(STAMP): pyproject.toml requirements.lock
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install -q -c requirements.lock uv
	$(BIN)/uv pip install -q --compile-bytecode --python $(BIN)/python -c requirements.lock \
	  -e ".[workflow,test,slurm,peers]"
	touch $(STAMP)

lint: $(STAMP)
	$(BIN)/ruff check src tests
	$(BIN)/snakemake --lint || true  # it asks for a conda environment per rule; tests/test_workflow.py accepts only that lint

lock: $(STAMP)
	( sed -n 1,2p requirements.lock; $(BIN)/python -m pip freeze --exclude-editable --exclude replicate ) > requirements.lock.new
	mv requirements.lock.new requirements.lock

clean:
	rm -rf results logs .snakemake
