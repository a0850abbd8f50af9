# The two commands a new user needs: `make demo` and `make test`.
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

.PHONY: all setup build demo test bench format clean models

all: build

setup build:
	BUILD_DIR=$(BUILD_DIR) ./scripts/setup.sh

demo: build
	./$(BUILD_DIR)/apps/hoikit/hoikit demo --out $(BUILD_DIR)/demo_session --force

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

bench: build
	./$(BUILD_DIR)/bench/hoikit_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

# The hand detector's ONNX models (fetched and converted once; setup runs this too).
models:
	./tools/models/fetch_and_convert.sh $(BUILD_DIR)/models

format:
	find src apps bench -name '*.h' -o -name '*.cc' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR)
