# The two commands of the README:
#   make replicate   install the pinned environment, rerun every result, build the book
#   make test        install the pinned environment, run the unit tests
PYTHON ?= python3
VENV ?= .venv
FIDELITY ?= publication
CORES ?= 2
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: replicate test install lint lock clean

replicate: $(STAMP)
	$(BIN)/snakemake --cores $(CORES) --config fidelity=$(FIDELITY)
	@echo "book: results/book/html/index.html"

test: $(STAMP)
	$(BIN)/python -m pytest

install: $(STAMP)

$(STAMP): pyproject.toml requirements.lock
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --upgrade pip
	$(BIN)/python -m pip install -c requirements.lock -e ".[workflow,test,slurm,peers]"
	touch $(STAMP)

lint: $(STAMP)
	$(BIN)/ruff check src tests
	$(BIN)/snakemake --lint || true  # it asks for a conda environment per rule; tests/test_workflow.py accepts only that lint

lock: $(STAMP)
	( sed -n 1,2p requirements.lock; $(BIN)/python -m pip freeze --exclude-editable ) > requirements.lock.new
	mv requirements.lock.new requirements.lock

clean:
	rm -rf results logs .snakemake
