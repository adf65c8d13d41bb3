# auv-fmu: the two commands a newcomer runs are `make demo` and `make test`.
# Every target installs what it needs: Rust crates through cargo, Python packages into .venv.

SHELL := /bin/bash
CARGO ?= cargo
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
MODEL_ID := auv_fmu
FMU := target/fmu/$(MODEL_ID).fmu
LIB := target/release/lib$(MODEL_ID).so

.PHONY: demo test fmu bench train lint venv rust-test py-test clean

## The main job: build the FMU and fly the test path on its autopilots through FMPy.
demo: fmu venv
	$(PY) examples/simulate_pid.py $(FMU)

## Everything a newcomer needs, then every test suite.
test: fmu venv rust-test py-test

## Package target/fmu/auv_fmu.fmu (model description, linux64 binary, documentation).
fmu:
	$(CARGO) build --release --locked -p auv-fmu
	$(CARGO) run --release --locked -q -p fmu-pack -- \
		--model-description modelDescription/modelDescription.xml \
		--library $(LIB) --out $(FMU)

venv: $(VENV)/.installed

$(VENV)/.installed: python/pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e './python[dev]'
	touch $@

rust-test:
	$(CARGO) test --locked --workspace --release

py-test: fmu venv
	AUV_FMU=$(FMU) $(PY) -m pytest -q python/tests

lint:
	$(CARGO) fmt --all --check
	$(CARGO) clippy --workspace --all-targets --locked -- -D warnings

bench: fmu venv
	$(CARGO) bench --locked -p auv-fmu

clean:
	rm -rf target $(VENV)
