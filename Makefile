# Front door of pushbelt. `make demo` and `make test` do all set-up on a fresh Debian 12 machine:
# missing Debian packages (scripts/deps.sh, apt-get only), configure, build, then run.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_FLAGS ?=
DEMO_OUT ?= out/demo
VALIDATE_OUT ?= out/validate

.PHONY: all deps configure build demo test test-sanitize bench validate validate-quick validate-shift validate-slip-control \
        validate-slip-control-quick docs clean

all: build

deps:
	@./scripts/deps.sh

$(BUILD)/CMakeCache.txt:
	@$(MAKE) --no-print-directory deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

# The reference variator (P811 beltbox, embedded): geometry, then what later stages add.
demo: build
	@./scripts/demo.sh $(BUILD) $(DEMO_OUT)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

# The fast tests (every folder but the physics cases of tests/validation) built with AddressSanitizer
# and UndefinedBehaviorSanitizer in their own build directory; any report fails the run. CI runs it.
# -O1 -g1 (the sanitizers' own advice, with line tables for their reports) builds in about half the
# time of -O2 -g, the largest part of CI's time.
# SANITIZE_SKIP leaves out the tests whose cost is only the length of a run (10-28 times slower
# under the sanitizers: 690 s and 635 s of CI's 5400 s for the first two). Each of their code paths
# is run sanitized by a shorter test: the ring layer by every belt test, the shock's pulse by
# TorqueShock.RaisedCosinePulseHasItsPeakAndImpulse and the slip-control tests, the free block by
# Integrator.SpinAboutAPrincipalAxisStaysPut, results.h5's writer by CheckpointFile's resumed run and
# the Hdf5File tests, the MPI ranks by CmdValidate.UnderMpirun. All of them run in `make test`.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_SKIP ?= ^(RingLayer\.CapstanRatioAtTheSlidingLimitIsExpMuAlpha|TorqueShock\.ShockBeyondTheCapacityMakesTheBeltSlip|Integrator\.FreeBlockKeepsEnergyAndAngularMomentumOver1e5Steps|Integrator\.WithoutTheGyroscopicTermAFreeBlockKeepsItsBodySpin|RingLayer\.NoFrictionNoTensionChange|results_file_h5|CmdSweep\.UnderMpirunTheRanksSplitTheCasesAndTheTableIsTheSame)$$
test-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	  -DPUSHBELT_BENCH=OFF -DPUSHBELT_NATIVE=OFF -DPUSHBELT_PYTHON=OFF \
	  -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" \
	  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined"
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 900 -LE '^validation$$' -E '$(SANITIZE_SKIP)'

# Benchmarks: each step benchmark 3 times (medians in the table), the lean baseline kernel before
# and after them, one revolution beside the baseline, the revolutions the reference run takes to a
# steady state with the elastic and with the creeping stick and with every physics feature on
# (STEADY_RUNS picks them: about 20 min for all three); build/bench-results/*.json and table.md.
BENCH_REPETITIONS ?= 3
bench: build
	@mkdir -p $(BUILD)/bench-results
	@./scripts/bench_baseline.sh $(BUILD) before
	@for b in $(BUILD)/bench/*_bench; do \
	  [ -x "$$b" ] || continue; \
	  echo "== $$b"; \
	  "$$b" --benchmark_repetitions=$(BENCH_REPETITIONS) --benchmark_counters_tabular=true \
	    --benchmark_out=$(BUILD)/bench-results/$$(basename $$b).json --benchmark_out_format=json || exit 1; \
	done
	@./scripts/bench_baseline.sh $(BUILD) after
	@./scripts/bench_revolution.sh $(BUILD)
	@./scripts/bench_steady.sh $(BUILD)
	@/usr/bin/python3 scripts/bench_table.py $(BUILD)/bench-results

# The validation report (docs/validation.md): element level against the reduced models. Resumes
# from the runs already in the output directory. A failed check exits 4 unless an ablation
# (--ablation DIR) shows it to be a reduced-model simplification. validate-quick is the CI version
# (.ci/run, about 16 min on 2 cores); until the element-level failures of issue 14 are fixed it
# passes --allow-diagnosed, so that CI stops only on a failure without a measured cause. The report
# and metrics.json name every failure as one either way.
validate: build
	$(BUILD)/pushbelt validate --out $(VALIDATE_OUT) --jobs $(JOBS)

validate-quick: build
	$(BUILD)/pushbelt validate --quick --allow-diagnosed --out $(VALIDATE_OUT)-quick --jobs $(JOBS)

# Creep-mode shifting with deformable sheaves, thesis figs 2.20-2.21 (docs/sheaves.md): the full
# shift experiment, about 35 min on one core (finished cases are kept: a rerun resumes). A rule
# without recipe, so `validate` gains it whatever else it runs. Its three ring layers are 0.74 mm
# thick: the reference pack's 12 x 0.185 mm, so the belt keeps its axial stiffness, mass and so its
# play at the 30 kN cases (three 0.185 mm layers gain 0.39 mm of play there, 12 gain 0.10 mm).
validate: validate-shift
validate-shift: build
	OMP_NUM_THREADS=1 $(BUILD)/pushbelt shift-experiment assets/scenarios/p811_deformable.yaml \
	  --set belt.rings.layers=3 --set belt.rings.thickness=0.00074 --set belt.rings.nodes_per_layer=70 \
	  --jobs $(JOBS) --out $(VALIDATE_OUT)/shift

# Slip control against safety-factor clamping, thesis ch. 7 (docs/control.md): efficiency against
# torque at LOW, MED and OD for three clamping strategies, a torque shock and a setpoint step, 37
# runs of 0.45-0.75 s (several hours on 2 cores; finished runs are kept, a rerun resumes).
# validate-quick runs its quick plan (MED 80 N m: the hold and the shock under both strategies, 2
# runs, about 12 min on 2 cores) before the report, which reads it as case 8.
validate: validate-slip-control
validate-slip-control: build
	OMP_NUM_THREADS=1 $(BUILD)/pushbelt experiment slip-control assets/scenarios/p811_slip_control.yaml \
	  --jobs $(JOBS) --out $(VALIDATE_OUT)/slip-control
validate-quick: validate-slip-control-quick
validate-slip-control-quick: build
	OMP_NUM_THREADS=1 $(BUILD)/pushbelt experiment slip-control assets/scenarios/p811_slip_control.yaml --quick \
	  --jobs $(JOBS) --out $(VALIDATE_OUT)-quick/slip-control

# Regenerates docs/scenario.md from the schema (a test checks they agree).
docs: build
	$(BUILD)/pushbelt scenario --doc > docs/scenario.md

clean:
	rm -rf $(BUILD)
