# The two commands a new user needs: `make demo` and `make test`.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

.PHONY: all setup build demo test bench format clean models python

all: build

setup build:
	BUILD_DIR=$(BUILD_DIR) ./scripts/setup.sh

# The demo needs only the program: its packages, its target, no models (SETUP_FOR=demo).
demo:
	SETUP_FOR=demo BUILD_DIR=$(BUILD_DIR) ./scripts/setup.sh
	./$(BUILD_DIR)/apps/hoikit/hoikit demo --out $(BUILD_DIR)/demo_session --force

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	./$(BUILD_DIR)/bench/hoikit_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# The Python module alone (build/python: PYTHONPATH=build/python python3 -c 'import hoikit').
python:
	cmake --build $(BUILD_DIR) --target hoikit_python

# The hand detector's ONNX models (fetched and converted once; setup runs this too).
models:
	./tools/models/fetch_and_convert.sh $(BUILD_DIR)/models

format:
	find src apps bench -name '*.h' -o -name '*.cc' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR)

# Fuzzing the readers (tests/fuzz, docs/fuzzing.md): clang-14 + libFuzzer with
# AddressSanitizer and UndefinedBehaviorSanitizer on the readers in $(FUZZ_DIR); each target runs for
# FUZZ_SECONDS from the seed corpora in tests/data/fuzz/corpus.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= csv yaml keypoints eval ply ranging device_line
# ccache when installed (a CI machine may have none).
CCACHE := $(shell command -v ccache 2>/dev/null)
DEBUG_FLAGS = -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
	$(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

.PHONY: fuzz test-asan
fuzz:
	cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DHOIKIT_FUZZ=ON $(DEBUG_FLAGS)
	ninja -C $(FUZZ_DIR) -j $(JOBS) $(addprefix hoikit_fuzz_,$(FUZZ_TARGETS))
	./scripts/run_fuzz.sh $(FUZZ_DIR) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer (GCC, -O1
# -g1) in $(ASAN_DIR). Slow (docs/fuzzing.md has the measured figures); CI runs the
# subset below instead.
ASAN_DIR ?= build-asan
ASAN_ENV = ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1
.PHONY: test-asan-ci
test-asan:
	cmake -S . -B $(ASAN_DIR) -G Ninja $(DEBUG_FLAGS) -DCMAKE_UNITY_BUILD=ON \
	  -DHOIKIT_SANITIZE=address,undefined
	ninja -C $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && $(ASAN_ENV) ctest --output-on-failure -j $(JOBS)

# CI's sanitizer subset (.ci/run, after `make test`), in its own folder $(ASAN_CI_DIR): only
# the target hoikit_sanitizer_ci (the libraries, their unit tests listed in
# cmake/hoikit.cmake, the fuzz regression replay and the hoikit program) and the tests
# labelled sanitizer_ci (those unit tests, the replay, the CLI's bad-input tests). At -O0 and
# as a unity build: measured cold, 44 CPU-minutes for the build and the tests
# (docs/fuzzing.md).
ASAN_CI_DIR ?= build-asan-ci
test-asan-ci:
	cmake -S . -B $(ASAN_CI_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O0 -g1 -DNDEBUG" \
	  $(if $(CCACHE),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache) -DCMAKE_UNITY_BUILD=ON \
	  -DHOIKIT_SANITIZE=address,undefined
	ninja -C $(ASAN_CI_DIR) -j $(JOBS) hoikit_sanitizer_ci
	cd $(ASAN_CI_DIR) && $(ASAN_ENV) ctest --output-on-failure -j $(JOBS) -L sanitizer_ci
