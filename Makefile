# auv-fmu: the two commands a newcomer runs are `make demo` and `make test`.
# Every target installs what it needs: Rust crates through cargo, Python packages into .venv.

SHELL := /bin/bash
CARGO ?= cargo
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
MODEL_ID := auv_fmu
FMU := target/fmu/$(MODEL_ID).fmu
# The shipped library: built by zig against an old glibc so that it loads on older distributions.
TARGET := x86_64-unknown-linux-gnu
GLIBC_BASELINE := 2.17
LIB := target/$(TARGET)/release/lib$(MODEL_ID).so
PACK := target/release/fmu-pack
CARGO_ABOUT_VERSION := 0.9.3

.PHONY: demo eval test wheel fmu agents agents3 ssp guid bench train lint venv venv-demo venv-fmugym rust-test py-test clean runtime pid-tuned pid-robust pid-operational pid-adaptive laws colav-classical colav-field colav-detour colav-learned

RUNTIME := target/release/auv-policy-run
# The committed agents in the controller grammar of the runtime and of `auv-fmu-gym eval`.
CONTROLLERS := --controller pid --controller pair=policies/cross_track.json+policies/vertical_track.json \
	--controller e2e=policies/path_following.json --controller pid-tuned=policies/pid_tuned.json \
	--controller pid-robust=policies/pid_robust.json
# Among obstacles (docs/COLAV.md): the PID path follower, the FMU's classical avoidance rule, tuned, and the committed
# learned agent (docs/RESULTS.md section 9).
COLAV_CONTROLLERS := --controller pid --controller classical=policies/colav_classical.json \
	--controller learned=policies/colav.json
# Where the model is wrong (docs/RESULTS.md section 8): the two tuned PIDs, the committed pair and the committed
# residual agents on the robust-tuned PID, paired against the robust-tuned PID on the robust suite's test split in
# the conditions of issue 25's target (the nominal vehicle, 30% coefficient mismatch, everything uncertain at once).
ROBUST_CONTROLLERS := --controller pid-robust=policies/pid_robust.json --controller pid-tuned=policies/pid_tuned.json \
	--controller pair=policies/cross_track.json+policies/vertical_track.json \
	--controller residual=policies/pid_robust.json+policies/residual_rudder.json+policies/residual_elevator.json

## The main job, about three minutes on a new machine: build the FMU, fly the test path on its autopilots through
## FMPy, then `auv-fmu-gym report`: the committed controllers (the PIDs, the PID-assisted pair, the end-to-end and
## residual agents, the classical and learned avoidance) on a sample of the test splits, a few hundred flights by the
## Rust policy runtime, as one compact table with intervals, and target/report/index.html, one self-contained page
## with the flights in 3D, the avoidance at the walls and dead ends, the sonar over an avoidance and the tables.
## Its set-up overlaps pip with cargo: four jobs, so that the library's zig link starts as soon as zig is installed,
## while cargo compiles the runtime and pip installs FMPy (pip installs take turns on a lock).
REPORT := target/report
demo:
	$(MAKE) -j4 --no-print-directory fmu venv-demo runtime
	$(PY) examples/simulate_pid.py $(FMU)
	$(VENV)/bin/auv-fmu-gym report --fmu $(FMU) --out $(REPORT)

## The full evaluation (docs/EVALUATION.md), every scenario of the test splits: the trained PID-assisted pair, the
## end-to-end agent and the tuned PIDs beside the PID on the test path, then on the standard suite's test split (602
## scenarios each), with intervals and paired differences against the PID; where the model is wrong, the robust
## suite's test split in three conditions (300 scenarios each) against the robust-tuned PID; among obstacles, the
## colav suite's validation split and its walls and dead ends, the PID path follower beside the FMU's tuned
## classical avoidance rule and the learned agent. The documents land in target/eval/.
eval: fmu runtime
	$(RUNTIME) fly --fmu $(FMU) $(CONTROLLERS)
	$(RUNTIME) suite --fmu $(FMU) --suite standard --split test --threads 2 $(CONTROLLERS) \
		--json target/eval/standard-test.json
	$(RUNTIME) suite --fmu $(FMU) --suite robust --split test --condition nominal --condition mismatch-30 \
		--condition all --threads 2 $(ROBUST_CONTROLLERS) --baseline pid-robust --json target/eval/robust-test.json
	$(RUNTIME) suite --fmu $(FMU) --suite colav --split validation --threads 2 $(COLAV_CONTROLLERS) \
		--json target/eval/colav-validation.json
	$(RUNTIME) suite --fmu $(FMU) --suite colav --split test --condition horizontal --condition vertical \
		--condition deadend --condition deadend-closed --threads 2 $(COLAV_CONTROLLERS) \
		--json target/eval/colav-scenes.json

## The Rust policy runtime (policy-runtime/): runs exported agents in closed loop through the FMU's C API.
runtime:
	$(CARGO) build --release --locked -q -p policy-runtime

## Everything a newcomer needs, then every test suite. The set-up starts its jobs together, so that pip's installs
## (7 GiB of dev: disk, one core) overlap cargo's compiles (both cores): cargo calls take turns on the target folder
## and pip's into .venv on its lock, so that eight job slots run about one of each at a time (with three, cargo calls
## waiting for the lock held every slot and pip's first install waited 114 s). Then pytest on two workers and, beside
## it, the other suites one after the other: pytest's Ray start-ups, pip installs and subprocesses leave the cores
## idle for much of its run (measured: pytest 792 s on one worker, 314 s on two, with the other suites' 105 s run
## beside it). -O keeps each suite's output together.
test:
	$(MAKE) -j8 --no-print-directory test-setup
	$(MAKE) -j2 -O --no-print-directory py-test-run other-suites

.PHONY: other-suites check
other-suites:
	$(MAKE) -j1 --no-print-directory rust-test memcheck bench-smoke

## The contributor's inner loop, about two minutes warm: make lint's formatting and lints, the Rust unit tests, and
## pytest without the tests marked slow (python/pyproject.toml's markers: Ray, training runs, new environments).
## make test runs everything.
check: lint fmu fmu3 agents agents3 runtime venv-fmugym chromium
	$(CARGO) test --locked --workspace --profile test-release --lib --bins
	$(PYTEST_ENV) $(PY) -m pytest -q -n 2 --dist loadfile -m "not slow" --durations=10 python/tests

.PHONY: test-setup rust-build bench-build
test-setup: fmu fmu3 agents agents3 venv runtime iproute2 venv-fmugym wheel rust-build bench-build chromium

## Package target/fmu/auv_fmu.fmu (model description, linux64 binary, documentation and the license texts of the
## linked crates). The library is linked by zig against glibc $(GLIBC_BASELINE) and exports only the FMI functions, fmi2* and fmi3* (tests/portability.rs checks both).
## cargo runs every time and decides what is stale; the archive is rewritten only when an input is newer.
fmu: $(FMU)

# generationDateAndTime is the commit's time, not the build's, so that the same commit packs the same bytes.
GENERATION_DATE := $(shell TZ=UTC0 git log -1 --format=%cd --date=format-local:%Y-%m-%dT%H:%M:%SZ 2>/dev/null)

$(FMU): $(LIB) $(PACK) modelDescription/modelDescription.xml modelDescription/documentation/notes.html \
		$(wildcard modelDescription/documentation/licenses/*)
	$(PACK) --model-description modelDescription/modelDescription.xml --library $(LIB) --out $@ \
		--notes modelDescription/documentation/notes.html --licenses modelDescription/documentation/licenses \
		$(if $(GENERATION_DATE),--generation-date $(GENERATION_DATE))

## The FMI 3.0 form of the same FMU, target/fmu3/auv_fmu.fmu: the same library (it exports the fmi3* functions beside
## the fmi2* ones) under binaries/x86_64-linux/, and a model description that fmi3-description derives from the 2.0
## one (crates/model-description: arrays where the interface is one, sonar.closeness 15 x 15), the same documentation
## and license texts.
FMU3 := target/fmu3/$(MODEL_ID).fmu
FMI3_DESCRIPTION := target/fmu3/modelDescription.xml
FMI3_DESCRIBE := target/release/fmi3-description
.PHONY: fmu3
fmu3: $(FMU3)

$(FMI3_DESCRIBE): FORCE
	$(CARGO) build --release --locked -q -p model-description --bin fmi3-description

$(FMI3_DESCRIPTION): modelDescription/modelDescription.xml $(FMI3_DESCRIBE)
	$(FMI3_DESCRIBE) --from $< --out $@ --shape sonar.closeness=15x15

$(FMU3): $(LIB) $(PACK) $(FMI3_DESCRIPTION) modelDescription/documentation/notes.html \
		$(wildcard modelDescription/documentation/licenses/*)
	$(PACK) --model-description modelDescription/modelDescription.xml --fmi3 $(FMI3_DESCRIPTION) --library $(LIB) \
		--out $@ --notes modelDescription/documentation/notes.html --licenses modelDescription/documentation/licenses \
		$(if $(GENERATION_DATE),--generation-date $(GENERATION_DATE))

## The agent FMUs (crates/agent-fmu): every exported policy and control law in policies/ packed as an FMI 2.0
## co-simulation FMU,
## target/agents/NAME.fmu, with one library (built by zig against the same glibc baseline as the vehicle's) that
## reads its policy from resources/policy.json, and a model description that agent-describe derives from the
## policy file.
AGENT_POLICIES := policies/cross_track.json policies/vertical_track.json policies/path_following.json \
	policies/residual_rudder.json policies/residual_elevator.json policies/colav.json \
	policies/law_cross_track.json policies/law_vertical_track.json
AGENT_FMUS := $(patsubst policies/%.json,target/agents/%.fmu,$(AGENT_POLICIES))
AGENT_LIB := target/$(TARGET)/release/libauv_agent.so
AGENT_DESCRIBE := target/release/agent-describe

agents: $(AGENT_FMUS)

$(AGENT_LIB): zig-tools FORCE
	$(ZIGBUILD) --release --locked -q -p agent-fmu --lib \
		--target $(TARGET).$(GLIBC_BASELINE)

$(AGENT_DESCRIBE): FORCE
	$(CARGO) build --release --locked -q -p agent-fmu --bin agent-describe

target/agents/%.fmu: policies/%.json $(AGENT_LIB) $(AGENT_DESCRIBE) $(PACK)
	mkdir -p target/agents/$*
	cp $< target/agents/$*/policy.json
	$(AGENT_DESCRIBE) target/agents/$*/policy.json --out target/agents/$*/modelDescription.xml \
		--notes target/agents/$*/notes.html
	$(PACK) --model-description target/agents/$*/modelDescription.xml --library $(AGENT_LIB) --out $@ \
		--notes target/agents/$*/notes.html --resource target/agents/$*/policy.json \
		$(if $(GENERATION_DATE),--generation-date $(GENERATION_DATE))

## The same agents as FMI 3.0 co-simulation FMUs, target/agents3/NAME.fmu: the same library (it exports the fmi3*
## functions beside the fmi2* ones) under binaries/x86_64-linux/, the same policy, and the model description that
## fmi3-description derives from the agent's 2.0 one (the observation families as arrays, obs_ct of 16), which the
## library derives again at fmi3InstantiateCoSimulation by the same rule.
AGENT_FMUS3 := $(patsubst policies/%.json,target/agents3/%.fmu,$(AGENT_POLICIES))
.PHONY: agents3
agents3: $(AGENT_FMUS3)

target/agents3/%.fmu: target/agents/%.fmu $(FMI3_DESCRIBE) $(AGENT_LIB) $(PACK)
	mkdir -p target/agents3/$*
	$(FMI3_DESCRIBE) --from target/agents/$*/modelDescription.xml --out target/agents3/$*/modelDescription.xml
	$(PACK) --model-description target/agents/$*/modelDescription.xml --fmi3 target/agents3/$*/modelDescription.xml \
		--library $(AGENT_LIB) --out $@ --notes target/agents/$*/notes.html --resource target/agents/$*/policy.json \
		$(if $(GENERATION_DATE),--generation-date $(GENERATION_DATE))

## The closed loops as co-simulation systems (auv_fmu_gym.cosim): target/ssp/auv_agents.ssp (the vehicle, the
## cross-track and vertical-track agent FMUs, the connections and the autopilot switches the agents declare) and
## target/ssp/auv_end_to_end.ssp, and the same systems as OSP folders (target/ssp/NAME/OspSystemStructure.xml with
## the FMUs beside it). Refuses agents trained for another vehicle GUID. examples/systems/README.md: how to run them.
## target/ssp3: the same systems of the FMI 3.0 FMUs (experiments/fmi3-masters/results.md: which masters fly them).
ssp: fmu agents fmu3 agents3 venv
	$(PY) -m auv_fmu_gym.cosim agents --vehicle $(FMU) --agents target/agents --out target/ssp
	$(PY) -m auv_fmu_gym.cosim agents --vehicle $(FMU3) --agents target/agents3 --out target/ssp3

## One wheel under dist/ that installs with pip and needs no Rust: the Python package with, in
## auv_fmu_gym/_bundled/, the FMU (byte for byte $(FMU), and its FMI 3.0 form $(FMU3) in fmu3/), the agent FMUs
## (and their FMI 3.0 forms in agents3/),
## configs/, the committed policies and gains files, and auv-policy-run linked by zig against glibc
## $(GLIBC_BASELINE) like the FMU (the command on the user's path is the package's entry point that execs it);
## beside it the native vector environment's extension (the module auv_fmu_native of make native's wheel).
## setuptools builds it from a staged copy of python/ (target/wheel/src), so that nothing built lands in the source
## tree; python/setup.py gives the platform tag.
WHEEL_RUNTIME := target/$(TARGET)/release/auv-policy-run
WHEEL_SRC := target/wheel/src
WHEEL_POLICIES := $(AGENT_POLICIES) policies/pid_tuned.json policies/pid_robust.json policies/colav_classical.json \
	policies/colav_field.json policies/colav_detour.json
WHEEL_VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' python/pyproject.toml)
WHEEL_FILE := $(CURDIR)/dist/auv_fmu_gym-$(WHEEL_VERSION)-cp311-abi3-manylinux_2_17_x86_64.whl
.PHONY: wheel
wheel: $(FMU) $(FMU3) $(AGENT_FMUS) $(AGENT_FMUS3) zig-tools $(VENV)/.lock-build-system $(VENV)/.native
	$(ZIGBUILD) --release --locked -q -p policy-runtime --bin auv-policy-run --target $(TARGET).$(GLIBC_BASELINE)
	rm -rf $(WHEEL_SRC) dist && mkdir -p $(WHEEL_SRC) dist
	cp -rL python/pyproject.toml python/setup.py python/README.md python/LICENSE python/auv_fmu_gym $(WHEEL_SRC)/
	find $(WHEEL_SRC) -name __pycache__ -prune -exec rm -rf {} +
	b=$(WHEEL_SRC)/auv_fmu_gym/_bundled && mkdir -p $$b/fmu $$b/fmu3 $$b/agents $$b/agents3 $$b/bin $$b/policies && \
		cp $(FMU) $$b/fmu/ && cp $(FMU3) $$b/fmu3/ && cp $(AGENT_FMUS) $$b/agents/ && cp $(AGENT_FMUS3) $$b/agents3/ && cp $(WHEEL_RUNTIME) $$b/bin/ && \
		cp -r configs $$b/ && cp $(WHEEL_POLICIES) $$b/policies/
	$(PY) -m zipfile -e $(NATIVE_WHEELS)/auv_fmu_native-*.whl $(WHEEL_SRC)/native-wheel && \
		mv $(WHEEL_SRC)/native-wheel/auv_fmu_native $(WHEEL_SRC)/ && rm -rf $(WHEEL_SRC)/native-wheel
	$(PY) -m pip wheel --quiet --no-deps --no-build-isolation -w dist $(WHEEL_SRC)
	@ls -l dist/*.whl

$(LIB): zig-tools FORCE
	$(ZIGBUILD) --release --locked -q -p auv-fmu \
		--target $(TARGET).$(GLIBC_BASELINE)

$(PACK): FORCE
	$(CARGO) build --release --locked -q -p fmu-pack

.PHONY: zig-tools memcheck valgrind FORCE
FORCE:

## zig and cargo-zigbuild come from PyPI (the build extra's lock): both land in .venv/bin, which the zigbuild rules
## put first on PATH so that `cargo zigbuild` finds them.
zig-tools: $(VENV)/.lock-build

ZIGBUILD := PATH=$(CURDIR)/$(VENV)/bin:$$PATH CARGO_ZIGBUILD_PYTHON_PATH=$(CURDIR)/$(PY) $(CARGO) zigbuild
# zig's compiled glibc stubs and cargo-zigbuild's linker wrappers would go to $HOME/.cache: under target/ unless the
# caller chose (.ci/run does), so that no build (maturin --zig's included) writes into the home folder.
export ZIG_GLOBAL_CACHE_DIR ?= $(CURDIR)/target/zig
export CARGO_ZIGBUILD_CACHE_DIR ?= $(CURDIR)/target/cargo-zigbuild

## The full license texts of the crates linked into the library, regenerated from Cargo.lock by cargo-about (installed
## when missing or of another version; about.toml, templates in about/) into $(LICENSES): index.html for the reader,
## crates.txt (name version) for tests/licenses.rs, which fails under make test when the list is stale.
.PHONY: licenses
LICENSES := modelDescription/documentation/licenses

licenses:
	@$(CARGO) install --list | grep -qx 'cargo-about v$(CARGO_ABOUT_VERSION):' || \
		$(CARGO) install --locked cargo-about --version $(CARGO_ABOUT_VERSION) --features cli
	$(CARGO) fetch --locked
	mkdir -p $(LICENSES)
	$(CARGO) about generate --frozen --fail --name index.html -o $(LICENSES)/index.html about
	$(CARGO) about generate --frozen --fail --name crates.txt -o $(LICENSES)/crates.txt about

## The vehicle's GUID, derived from the model description (without its GUID) and the behaviour fingerprint of
## fmu-src/model/fingerprint.rs, written into modelDescription/modelDescription.xml (tests/provenance.rs fails when
## it is stale). After it changes: re-evaluate the committed policies and restamp them (auv-fmu-gym restamp).
guid:
	$(CARGO) run --release --locked -q --bin auv-fmu-guid -- --write

## valgrind's memcheck over a full life cycle of the shipped library (crates/fmi-import/examples/lifecycle.rs), through
## its FMI 2.0 functions (target/fmu) and its FMI 3.0 ones (target/fmu3).
memcheck: fmu fmu3 valgrind
	$(CARGO) build --release --locked -q -p fmi-import --example lifecycle
	valgrind --error-exitcode=1 --leak-check=full --quiet target/release/examples/lifecycle $(FMU)
	valgrind --error-exitcode=1 --leak-check=full --quiet target/release/examples/lifecycle $(FMU3)

valgrind:
	@command -v valgrind >/dev/null || { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y valgrind; }

# Debian's Chromium for python/tests/test_report.py, which opens the demo's report in a real browser (Playwright
# drives it; it never downloads a browser of its own)
.PHONY: chromium
chromium:
	@command -v chromium >/dev/null || { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium; }

# `ip netns` for python/tests/test_cluster.py's loopback-only network namespace
.PHONY: iproute2
iproute2:
	@command -v ip >/dev/null || { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y iproute2; }

## The Python side in .venv, one install stamp per extra of python/pyproject.toml, each from its lock in python/locks/
## (every package pinned with its hashes; pip refuses anything else). make demo installs build, demo and report (a few hundred
## MB); everything else installs dev (all extras and the test tools) and the package itself, editable.
EXTRAS := build demo report train jax eval tune cosim ray onnx wheel distill
LOCKS := python/locks
venv-demo: $(VENV)/.lock-build $(VENV)/.lock-demo $(VENV)/.lock-report $(VENV)/.package
# zig first: the library's link waits for it, FMPy and the package only the flights (pip's lock is taken in no set
# order, so the order is spelled out)
$(VENV)/.lock-demo: | $(VENV)/.lock-build
$(VENV)/.lock-report: | $(VENV)/.lock-build
$(VENV)/.lock-build-system: | $(VENV)/.lock-build
venv: $(VENV)/.lock-dev $(VENV)/.package $(VENV)/.native

$(PY):
	$(PYTHON) -m venv $(VENV)

# pip installs into one environment take turns (flock), so that make -j may run them beside each other's prerequisites.
PIP_INSTALL := flock $(VENV)/.pip-lock $(PY) -m pip install --quiet

# dev holds about 7 GiB (PyPI's torch brings its CUDA libraries; Ray): on a full disk pip stops midway with "No space
# left on device" (seen in CI), so its install checks the free space first and says what it needs.
VENV_NEEDS_GIB := 8
CHECK_DISK = free=$$(df -Pk . | awk 'NR == 2 { print int($$4 / 1048576) }'); \
	if [ "$$free" -lt $(VENV_NEEDS_GIB) ]; then \
		echo "make venv: the Python environment needs about $(VENV_NEEDS_GIB) GiB; $(CURDIR) has $$free GiB free" >&2; \
		exit 1; \
	fi

$(VENV)/.lock-%: $(LOCKS)/%.txt | $(PY)
	$(if $(filter dev,$*),@$(CHECK_DISK))
	$(PIP_INSTALL) --require-hashes -r $<
	touch $@

## The native vector environment (crates/native-env: N FMU instances stepped per call from Python, PyO3): maturin
## builds it as a wheel of its own (auv-fmu-native, the module auv_fmu_native) into target/native, and pip installs it
## into .venv; presets choose it with `vector = "native"`. Part of `make venv`; the FMPy environments never need it.
NATIVE_WHEELS := target/native
NATIVE_SOURCES := Cargo.lock crates/native-env/Cargo.toml crates/native-env/pyproject.toml \
	$(wildcard crates/native-env/src/*.rs crates/fmi-import/src/*.rs crates/fmi-import/csrc/*)
.PHONY: native
native: $(VENV)/.native

# Linked by zig against glibc $(GLIBC_BASELINE) like the FMU (maturin --zig), for CPython's stable ABI from 3.11: the
# same extension goes into make wheel's one wheel.
# It needs the build extra alone (maturin, zig), so that its compile overlaps dev's install.
$(VENV)/.native: $(NATIVE_SOURCES) $(VENV)/.lock-build
	rm -rf $(NATIVE_WHEELS)
	PATH=$(CURDIR)/$(VENV)/bin:$$PATH $(VENV)/bin/maturin build --quiet --release --locked --zig \
		--compatibility manylinux_$(subst .,_,$(GLIBC_BASELINE)) -m crates/native-env/Cargo.toml -i $(PY) -o $(NATIVE_WHEELS)
	$(PIP_INSTALL) --no-deps --force-reinstall $(NATIVE_WHEELS)/auv_fmu_native-*.whl
	touch $@

# The package itself, editable and without dependencies (the locks hold them), built by the locked setuptools.
$(VENV)/.package: python/pyproject.toml $(VENV)/.lock-build-system
	$(PIP_INSTALL) --no-deps --no-build-isolation -e ./python
	touch $@

## Resolve python/locks/ again after python/pyproject.toml changed: dev.txt from all extras, then each extra's lock
## within dev.txt's versions, so that installing several extras in turn never changes a version. Versions already
## locked stay unless pyproject.toml asks otherwise.
.PHONY: lock
UV_COMPILE := $(VENV)/bin/uv pip compile --quiet --generate-hashes --python-version 3.11 \
	--python-platform x86_64-manylinux_2_28 --custom-compile-command 'make lock'
# The tools' locks (build, wheel) hold them alone, without the package's own dependencies: make demo can then start linking
# while pip is still installing FMPy.
EXTRA_OF = $(PY) -c 'import sys, tomllib; print(*tomllib.load(open(sys.argv[1], "rb"))["project"]["optional-dependencies"][sys.argv[2]], sep="\n")'
lock: $(VENV)/.lock-dev
	$(UV_COMPILE) python/pyproject.toml --all-extras -o $(LOCKS)/dev.txt
	for x in $(filter-out build wheel,$(EXTRAS)); do \
		$(UV_COMPILE) python/pyproject.toml --extra $$x -c $(LOCKS)/dev.txt -o $(LOCKS)/$$x.txt; done
	for x in build wheel; do \
		$(EXTRA_OF) python/pyproject.toml $$x | $(UV_COMPILE) - -c $(LOCKS)/dev.txt -o $(LOCKS)/$$x.txt; done
	echo 'setuptools>=68' | $(UV_COMPILE) - -o $(LOCKS)/build-system.txt
	$(UV_COMPILE) examples/fmugym/requirements.in -o $(LOCKS)/fmugym.txt

# cargo test rebuilds the rlib it links, not the cdylib the C-ABI tests load: build it first. The profile test-release
# (Cargo.toml) is release without its link-time optimization: target/test-release/.
rust-build:
	$(CARGO) build --locked --workspace --profile test-release

rust-test: rust-build
	$(CARGO) test --locked --workspace --profile test-release

## FMUGym (examples/fmugym) pins gymnasium below 0.30: an environment of its own, from its lock.
VENV_FMUGYM := .venv-fmugym
venv-fmugym: $(VENV_FMUGYM)/.lock
$(VENV_FMUGYM)/.lock: $(LOCKS)/fmugym.txt
	$(PYTHON) -m venv $(VENV_FMUGYM)
	$(VENV_FMUGYM)/bin/python -m pip install --quiet --require-hashes -r $<
	touch $@

# Two workers (pytest-xdist), each taking whole modules, so that a module's fixtures (a local Ray, the installed
# wheel) are made once.
PYTEST_ENV := AUV_FMU=$(FMU) AUV_AGENTS=$(CURDIR)/target/agents AUV_CHROMIUM=$$(command -v chromium)
PYTEST_ALL = $(PYTEST_ENV) AUV_WHEEL=$(WHEEL_FILE) $(PY) -m pytest -q -n 2 --dist loadfile --durations=15 python/tests
py-test: fmu fmu3 agents agents3 venv runtime iproute2 chromium venv-fmugym wheel
	$(PYTEST_ALL)

# make test's second stage: the same pytest run without checking its prerequisites again (test-setup has just made
# them; cargo's no-op builds and the wheel's re-packing took 50 s there).
.PHONY: py-test-run
py-test-run:
	$(PYTEST_ALL)

lint: venv
	$(CARGO) fmt --all --check
	$(CARGO) clippy --workspace --all-targets --locked -- -D warnings
	PYO3_PYTHON=$(CURDIR)/$(PY) $(CARGO) clippy -p auv-fmu-native --features python --all-targets --locked -- -D warnings
	$(VENV)/bin/ruff check --config python/pyproject.toml python examples experiments
	$(VENV)/bin/ruff format --check --config python/pyproject.toml python examples experiments
	$(VENV)/bin/lint-imports --no-cache python/pyproject.toml

## The benchmarks measure the library shipped in $(FMU), extracted with crates/fmi-import, through an absolute
## path (cargo runs each bench in its package's folder). bench-smoke (part of make test) runs every bench once,
## briefly, with AUV_BENCH_SMOKE=1: it checks that they run, its figures are not measurements.
## The bench's local Ray reads its authentication token from a file of the checkout's own (target/ray/auth_token),
## so that make test keeps nothing in the home folder (Ray would write ~/.ray/auth_token; CI checks that HOME stays
## empty).
.PHONY: bench-smoke
RAY_TOKEN := target/ray/auth_token
BENCH_ENV := AUV_FMU=$(CURDIR)/$(FMU) RAY_AUTH_TOKEN_PATH=$(CURDIR)/$(RAY_TOKEN) RAY_USAGE_STATS_ENABLED=0

$(RAY_TOKEN): | $(PY)
	mkdir -p $(@D)
	umask 077 && $(PY) -c 'import secrets; print(secrets.token_hex(32), end="")' > $@.tmp && mv $@.tmp $@

bench: fmu venv $(RAY_TOKEN)
	$(BENCH_ENV) $(CARGO) bench --locked -p auv-fmu --bench step
	$(BENCH_ENV) $(CARGO) bench --locked -p policy-runtime --bench closed_loop
	$(BENCH_ENV) $(PY) -m auv_fmu_gym.bench --ppo --rllib

# The benches compiled (bench-smoke and make bench run them; make test compiles them in its set-up).
bench-build:
	$(CARGO) bench --locked --no-run -q -p auv-fmu --bench step
	$(CARGO) bench --locked --no-run -q -p policy-runtime --bench closed_loop

bench-smoke: fmu venv $(RAY_TOKEN) bench-build
	AUV_BENCH_SMOKE=1 $(BENCH_ENV) $(CARGO) bench --locked -p auv-fmu --bench step
	AUV_BENCH_SMOKE=1 $(BENCH_ENV) $(CARGO) bench --locked -p policy-runtime --bench closed_loop
	AUV_BENCH_SMOKE=1 $(BENCH_ENV) $(PY) -m auv_fmu_gym.bench --ppo --rllib

## Train the committed agents and evaluate them beside the PID on the test split (about two hours on 2 cores):
## the cross-track agents with the `metres` preset (seeds 0-4), the pair chosen on the validation split by
## experiments/metres-pairs (with `metres-smooth` vertical-track agents, seeds 0-2); then the vertical-track agents of
## experiments/outtrack (the `metres-gaussian`, `-wide` and `-co` presets, 3 seeds each, 1M and 2M steps; `-co`
## trained with the chosen cross-track agent on the rudder), chosen on validation by its analyze.py (which also writes
## its test-split results there); the end-to-end agent with `fast` (seed 0).
TRAIN_RUNS := runs/CrossTrack-metres-seed0 runs/VerticalTrack-metres-gaussian-co-seed0 runs/PathFollowing-fast-seed0
GYM := AUV_FMU=$(FMU) $(VENV)/bin/auv-fmu-gym
CHOSEN = $$($(PY) -c "import json; print(json.load(open('$(1)'))['$(2)'])")

train: fmu venv runtime
	$(GYM) train e2e --preset fast --seeds 0 --jobs 1 --no-progress
	$(GYM) train vt --preset metres-smooth --seeds 0-2 --jobs 2 --no-progress
	AUV_FMU=$(FMU) bash experiments/metres-pairs/run.sh
	cp $(call CHOSEN,experiments/metres-pairs/chosen.json,cross_track) policies/cross_track.json
	cp policies/cross_track.json experiments/outtrack/policies/ct.json
	AUV_FMU=$(FMU) bash experiments/outtrack/run.sh
	cp $(call CHOSEN,experiments/outtrack/chosen.json,vertical_track) policies/vertical_track.json
	$(GYM) export runs/PathFollowing-fast-seed0 policies/path_following.json
	$(GYM) eval $(CONTROLLERS) --controller ct=policies/cross_track.json --controller vt=policies/vertical_track.json \
		--suite standard --split test --threads 2 --json policies/eval.json --markdown policies/eval.md
	$(GYM) plot --eval policies/eval.json $(CONTROLLERS) --run $(TRAIN_RUNS) --out policies/figures
	for r in $(TRAIN_RUNS); do mkdir -p policies/training/$$(basename $$r) && \
		cp $$r/run.json $$r/progress.csv $$r/validation.csv $$r/monitor.csv \
		policies/training/$$(basename $$r)/; done

## The tuned-PID baseline: Optuna over the rudder and elevator PID gains on the train split's first 20 scenarios per
## condition (calm, Gauss-Markov), the best 5 trials selected on the validation split (auv_fmu_gym/evaluation/pid_search.py).
pid-tuned: fmu venv runtime
	AUV_FMU=$(FMU) $(VENV)/bin/auv-fmu-gym tune-pid policies/pid_tuned.json --trials 150 --scenarios 20 --top 5

## The robust-tuned PID: the same search scored on the robust suite's uncertain conditions (a vehicle, sensors and
## actuators drawn per scenario), so that the classical answer to a wrong model gets the same effort as the agents.
pid-robust: fmu venv runtime
	AUV_FMU=$(FMU) $(VENV)/bin/auv-fmu-gym tune-pid policies/pid_robust.json --suite robust \
		--condition mismatch-30 --condition sensor-noise --condition actuators --condition all \
		--trials 150 --scenarios 10 --top 5 --no-progress

## The same search on the robust suite's operational conditions (issue 43: the severe payload, fouling, fin damage and
## thruster loss, both combined levels): policies/pid_operational.json, the classical baseline there
## (experiments/operational-mismatch).
pid-operational: fmu venv runtime
	AUV_FMU=$(FMU) $(VENV)/bin/auv-fmu-gym tune-pid policies/pid_operational.json --suite robust \
		--condition payload-severe --condition fouling-severe --condition fin-damage-severe \
		--condition thruster-loss-severe --condition combined-moderate --condition combined-severe \
		--trials 150 --scenarios 10 --top 5 --threads 2 --no-progress

## The adaptive PID (policies/pid_adaptive.json, policy-runtime/src/adaptive.rs): its estimator calibrated on the
## robust suite's nominal train scenarios, 8 candidates searched on the operational train scenarios and the best 3
## flown on validation (experiments/adaptive-pid; about 4 minutes). Its one test-split flight is `run.py test`.
pid-adaptive: fmu venv runtime
	$(PY) experiments/adaptive-pid/run.py calibrate
	$(PY) experiments/adaptive-pid/run.py search
	$(PY) experiments/adaptive-pid/run.py select

## The control laws (docs/CONTROL-LAWS.md): the committed pair distilled again into formulas by symbolic regression,
## five seeds of the DAgger loop on the standard suite's train split, and the pair of laws chosen on its validation
## split, written to policies/law_cross_track.json and law_vertical_track.json (experiments/distillation; about
## 8 minutes). Its one test-split flight is `run.py test`.
laws: fmu venv runtime
	$(PY) experiments/distillation/run.py distill --family pair
	$(PY) experiments/distillation/run.py select --family pair

## The classical avoidance rule: Optuna over its three parameters on the colav suite's train split (40 scenarios per
## level with obstacles), the best 5 trials selected on validation, then the validation split flown by the PID and the
## rule (experiments/colav-classical; about 14 minutes). Its values are also the FMU's avoidance.* defaults.
colav-classical: fmu venv runtime
	AUV_FMU=$(FMU) bash experiments/colav-classical/run.sh

## The second classical avoidance, the potential field the master flies through the autopilots' setpoints (issue 44):
## tuned as the rule was (150 trials, the 5 best on validation; policies/colav_field.json), then every method on the
## validation split and the field on the test split once (experiments/colav-field; about 13 minutes: 8 of tuning). A
## second run re-renders the test report from its kept rows.
colav-field: fmu venv runtime
	AUV_FMU=$(FMU) bash experiments/colav-field/run.sh
	$(PY) experiments/colav-field/analyze.py --stage validation
	$(PY) experiments/colav-field/analyze.py --stage test
	$(PY) experiments/colav-field/figures.py

## The stronger classical rule, the rule with a memory of its detour (issue 44): tuned as the rule and the field were
## (policies/colav_detour.json), then the classical methods on the validation split and the detour rule on the test
## split once (experiments/colav-detour). A second run re-renders the test report from its kept rows.
colav-detour: fmu venv runtime
	AUV_FMU=$(FMU) bash experiments/colav-detour/run.sh
	$(PY) experiments/colav-detour/analyze.py --stage validation
	$(PY) experiments/colav-detour/analyze.py --stage test

## Learned collision avoidance (issue 29): colav-paper (the authors' curriculum) and colav-mix (ours), 5 seeds each,
## two trainings at a time; the choice on the colav validation split, the chosen agent as policies/colav.json, the
## test split once per method and the figures (experiments/colav-learned; about 55 minutes: 50 of training). On the
## suites file's version 4 (50 validation scenarios a level) the choice is colav-paper seed 0, the committed agent
## since issue 44 (docs/RESULTS.md section 9); issue 29 chose colav-mix seed 0 on 10.
colav-learned: fmu venv runtime
	AUV_FMU=$(FMU) bash experiments/colav-learned/run.sh

clean:
	rm -rf target $(VENV) $(VENV_FMUGYM)
