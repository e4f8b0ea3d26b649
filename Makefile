# Lucent: the README's commands (make demo, make test) and the other targets it lists.
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
REPORT_ARGS ?=

.PHONY: deps configure build addon demo test test-asan reference report reference-report stability-report clean \
        fuzz-build fuzz fuzz-ci

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) > /dev/null || \
	  { cmake -S . -B $(BUILD); exit 1; }

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The Blender addon: $(BUILD)/lucent-blender.zip (lucent/*.py + lucent/liblucent.so.0).
addon: configure
	@cmake --build $(BUILD) -j $(JOBS) --target addon

demo: build
	@mkdir -p out
	@$(BUILD)/bin/lucent render --demo -o out/demo.png --width 640 --height 480 --aa adaptive

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The sanitizer build (docs/ROBUSTNESS.md "Sanitizers and leaks"): g++ with ASan and UBSan
# (cmake/sanitizers.cmake) in $(ASAN_BUILD), then every test of the labels in
# ASAN_LABELS under them: the unit, importer and C ABI suites. Left out: the
# POV-Ray and Cycles reference suites (pov_suite, cycles_suite, reference) and
# blender and bench, which render full-size images to compare or time them; under
# ASan that would take hours, and their code paths are the ones the unit,
# importer and C ABI tests already run. Tests that spawn bin/lucent run the
# sanitized binary. LeakSanitizer checks each test process at exit.
ASAN_BUILD ?= build-asan
ASAN_LABELS ?= math geometry image sampling bsdf render pov gltf cli capi stability hostile fuzz layers
# Tests that are wrong under ASan for a reason of ASan's own, by name (a ctest
# regex), each with the reason:
# - LimitsCli.DefaultBudgetFollowsTheSmallestLimit, LimitsCli.AFailedAllocationIsAClearError:
#   they run lucent under `ulimit -v`, and ASan cannot start there (it reserves
#   terabytes of shadow address space: "ReserveShadowMemoryRange failed").
ASAN_EXCLUDE ?= ^LimitsCli\.(DefaultBudgetFollowsTheSmallestLimit|AFailedAllocationIsAClearError)$$
ASAN_SUPP := $(CURDIR)/tests/sanitizers
ASAN_ENV := ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:abort_on_error=0:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1 \
  LSAN_OPTIONS=suppressions=$(ASAN_SUPP)/lsan.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$(ASAN_SUPP)/ubsan.supp
empty :=
space := $(empty) $(empty)
asan_label_re := ^($(subst $(space),|,$(strip $(ASAN_LABELS))))$$

test-asan: deps
	@cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Release -DLUCENT_SANITIZE=address,undefined,float-cast-overflow \
	  $(CMAKE_FLAGS) > /dev/null || { cmake -S . -B $(ASAN_BUILD); exit 1; }
	@cmake --build $(ASAN_BUILD) -j $(JOBS)
	@cd $(ASAN_BUILD) && $(ASAN_ENV) ctest --output-on-failure --no-tests=error -j $(JOBS) \
	  -L '$(asan_label_re)' $(if $(strip $(ASAN_EXCLUDE)),-E '$(ASAN_EXCLUDE)')

report: build
	@python3 reference/make_report.py --lucent $(BUILD)/bin/lucent-ref \
	  --out $(BUILD)/reference/report $(REPORT_ARGS)

# The POV-Ray reference suite (reference/pov): POV-Ray and Lucent side by side;
# then the Cycles suite (reference/cycles): Cycles and Lucent's path tracer;
# then the Blender addon's tests (tests/blender) against Cycles and POV-Ray.
reference-report: build
	@python3 reference/pov/suite_report.py --lucent $(BUILD)/bin/lucent \
	  --out $(BUILD)/reference/pov/report $(REPORT_ARGS); pov=$$?; \
	python3 reference/cycles/report.py --lucent $(BUILD)/bin/lucent \
	  --out $(BUILD)/reference/cycles/report; cyc=$$?; \
	(cd $(BUILD) && ctest -L blender -j $(JOBS) > /dev/null); \
	python3 tests/blender/report.py --results $(BUILD)/tests/blender/out \
	  --out $(BUILD)/reference/blender/report; bl=$$?; \
	test $$pov = 0 && test $$cyc = 0 && test $$bl = 0

# The stability suite (tests/stability, issue 6): run it, then the report
# $(BUILD)/reference/stability/index.html and figures.md.
stability-report: build
	@(cd $(BUILD) && ctest -L stability -j $(JOBS) --output-on-failure); st=$$?; \
	python3 reference/stability/make_report.py --figures $(BUILD)/stability/figures \
	  --out $(BUILD)/reference/stability --tests tests/stability; rp=$$?; \
	test $$st = 0 && test $$rp = 0

# Fuzzing (tests/fuzz, docs/ROBUSTNESS.md "Fuzzing"): a clang build of only the three
# libFuzzer targets in $(FUZZ_BUILD); `make fuzz` runs each for FUZZ_SECONDS,
# `make fuzz-ci` for FUZZ_CI_SECONDS and fails on any finding. Findings go to
# $(FUZZ_BUILD)/fuzz/findings/<target>/.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600
FUZZ_CI_SECONDS ?= 120

fuzz-build: deps
	@cmake -S . -B $(FUZZ_BUILD) -DLUCENT_FUZZ=ON -DCMAKE_BUILD_TYPE=Debug \
	  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ > /dev/null || \
	  { cmake -S . -B $(FUZZ_BUILD); exit 1; }
	@cmake --build $(FUZZ_BUILD) -j $(JOBS)

fuzz: fuzz-build
	@tests/fuzz/run_fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

fuzz-ci: fuzz-build
	@tests/fuzz/run_fuzz.sh $(FUZZ_BUILD) $(FUZZ_CI_SECONDS)

clean:
	rm -rf $(BUILD) out
