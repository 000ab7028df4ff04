# foglab: the commands of SPEC.md "Setup". Each target installs what is missing first (Debian packages only).
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=
# WERROR=ON: warnings are errors (-DFOGLAB_WERROR=ON). CI sets it (.ci/run); a local build stays lenient by default, so
# a newer compiler's new warnings do not stop it. Always passed, so the value never sticks in a build folder's cache.
WERROR ?= OFF
# ccache (installed by scripts/install-deps) with paths relative to the checkout, so that another clone of the same
# sources (CI's) reuses the objects of earlier builds on the machine.
export CCACHE_BASEDIR := $(CURDIR)
LAUNCHER := $(if $(shell command -v ccache),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# make sanitize: the whole suite under ASan + UBSan, in its own build folder (docs/reliability.md), at -O1 (the
# sanitizers' usual level: Eigen-heavy files compile much faster than at -O3), without the validation matrix (label
# `matrix`: minutes of CPU at -O3; make test runs it). Without the Python package: a pybind
# module under ASan needs libasan preloaded into the interpreter; `make test` runs the Python tests.
SANITIZE_DIR ?= build-sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1
# make fuzz: every libFuzzer target of fuzz/ for FUZZ_SECONDS each (FUZZ_TARGETS="log_npy cli_args" for some).
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 180
FUZZ_TARGETS ?=

.PHONY: all deps configure build test bench soak run clean sanitize fuzz

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DFOGLAB_WERROR=$(WERROR) $(LAUNCHER) $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# make bench: the Google Benchmark suite, then bench/study_bench.py (the Python package and its study runner;
# STUDY_BENCH_FLAGS=--smoke for a quick run).
STUDY_BENCH_FLAGS ?=
bench: build
	@$(BUILD_DIR)/bench/foglab_bench --benchmark_counters_tabular=true
	@PYTHONPATH=$(BUILD_DIR)/python /usr/bin/python3 bench/study_bench.py --cli $(BUILD_DIR)/foglab $(STUDY_BENCH_FLAGS)

soak: build
	@$(BUILD_DIR)/tests/foglab_soak

run: build
	@bash scripts/run-flagship $(BUILD_DIR)/foglab

sanitize: deps
	@cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=Release -DFOGLAB_BUILD_BENCH=OFF -DFOGLAB_BUILD_PYTHON=OFF \
	  -DFOGLAB_WERROR=$(WERROR) \
	  $(LAUNCHER) \
	  "-DCMAKE_CXX_FLAGS=$(SANITIZE_FLAGS)" "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG" \
	  "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" \
	  $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(SANITIZE_DIR) -j $(JOBS)
	@cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS) -LE matrix

fuzz: deps
	@cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 -DFOGLAB_FUZZ=ON $(LAUNCHER) \
	  -DFOGLAB_BUILD_TESTS=OFF -DFOGLAB_BUILD_BENCH=OFF -DFOGLAB_BUILD_PYTHON=OFF $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(FUZZ_DIR) -j $(JOBS) --target foglab_fuzz_targets
	@bash scripts/run-fuzz $(FUZZ_DIR) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

clean:
	@rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
