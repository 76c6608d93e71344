# The two set-up commands: `make demo` and `make test`. Each installs what is missing first.
BUILD      ?= build
ASAN_BUILD ?= build-asan
JOBS       ?= $(shell nproc)
PREFIX     ?= /usr/local
DEMO       ?= examples/default.nsc
DEMO_OUT   := out/$(basename $(notdir $(DEMO))).png
export BUILD ASAN_BUILD JOBS

.PHONY: all deps test-deps build demo test test-release test-asan install package evaluation corpus corpus-render reserved-words clean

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
	$(BUILD)/nsc render $(DEMO) -o $(DEMO_OUT) --width 800 --height 600
	@echo "demo image: $(abspath $(DEMO_OUT))"

# The whole suite in the Release tree and in the ASan + UBSan tree; ends with the time of each
# phase and the list of skipped tests with their reasons (tests/support/run_suite.sh).
test: test-deps
	@bash tests/support/run_suite.sh release asan

test-release: test-deps
	@bash tests/support/run_suite.sh release

test-asan: test-deps
	@bash tests/support/run_suite.sh asan

# `make install` (PREFIX=/usr/local; use sudo for a system prefix) and `make package` (a .deb
# in $(BUILD)/, installable with `apt-get install ./build/nsc_*.deb`).
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

package: build
	@bash cmake/install-deps.sh --package
	cd $(BUILD) && cpack -G DEB
	@ls $(BUILD)/nsc_*.deb

# Regenerates docs/evaluation.md and docs/images/eval/ (nsc bench on the examples, scaling,
# stability; about 15 minutes here). Needs gnuplot for the charts (make test-deps installs it).
evaluation: test-deps build
	sh tests/bench/evaluate.sh $(BUILD)

# POV-Ray's example scenes through nsc: rewrites docs/compatibility.md's tables.
corpus: test-deps build
	python3 tests/corpus/check_corpus.py --nsc $(BUILD)/nsc --expect tests/corpus/parse_expected.txt \
	  --report docs/compatibility.md

# POV-Ray's example scenes rendered by povray and nsc and compared (tens of minutes).
corpus-render: test-deps build
	python3 tests/corpus/render_corpus.py --nsc $(BUILD)/nsc --report docs/compatibility.md

# lang/syntax/reserved_words.cpp against povray itself (minutes: one povray run per word).
reserved-words: test-deps
	python3 tests/corpus/check_reserved_words.py

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) out
