# The two set-up commands: `make demo` and `make test`. Each installs what is missing first.
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
DEMO       ?= examples/default.nsc
DEMO_OUT   := out/$(basename $(notdir $(DEMO))).png

.PHONY: all deps test-deps build demo test test-release test-asan evaluation clean

all: build

deps:
	@bash cmake/install-deps.sh

test-deps:
	@bash cmake/install-deps.sh --test

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	@mkdir -p out
	$(BUILD)/nsc render $(DEMO) -o $(DEMO_OUT)
	@echo "$(abspath $(DEMO_OUT))"

test-release: test-deps build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

$(ASAN_BUILD)/build.ninja:
	cmake -S . -B $(ASAN_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNSC_SANITIZE=ON

test-asan: test-deps $(ASAN_BUILD)/build.ninja
	cmake --build $(ASAN_BUILD) -j $(JOBS)
	cd $(ASAN_BUILD) && ctest --output-on-failure -j $(JOBS) -LE no-sanitizer

test: test-release test-asan

# Regenerates docs/evaluation.md and docs/images/eval/ (nsc bench on the examples, scaling,
# stability; about 15 minutes here). Needs gnuplot for the charts (make test-deps installs it).
evaluation: test-deps build
	sh tests/bench/evaluate.sh $(BUILD)

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) out
