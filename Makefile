# foglab: the commands of SPEC.md "Setup". Each target installs what is missing first (Debian packages only).
BUILD_DIR ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build test bench soak run clean

all: build

deps:
	@bash scripts/install-deps

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	@$(BUILD_DIR)/bench/foglab_bench --benchmark_counters_tabular=true

soak: build
	@$(BUILD_DIR)/tests/foglab_soak

run: build
	@bash scripts/run-flagship $(BUILD_DIR)/foglab

clean:
	@rm -rf $(BUILD_DIR)
