# ARTSS top-level commands. `make run` and `make test` are the two a new user needs; both install
# whatever Debian packages are missing first (scripts/deps.sh), then build with CMake.

BUILD       ?= build
BUILD_SAN   ?= build-san
JOBS        ?= $(shell nproc 2>/dev/null || echo 2)
SCENARIO    ?= data/scenarios/default.yaml
ARTSS_FLAGS ?=

.PHONY: all deps deps-test build build-san run test test-fast bench format clean

all: build

deps:
	@scripts/deps.sh

deps-test:
	@scripts/deps.sh --test

$(BUILD)/CMakeCache.txt:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

$(BUILD_SAN)/CMakeCache.txt:
	CC=clang cmake -S . -B $(BUILD_SAN) -DCMAKE_BUILD_TYPE=Debug -DARTSS_SANITIZE=ON -DARTSS_FUZZ=ON

build-san: deps-test $(BUILD_SAN)/CMakeCache.txt
	cmake --build $(BUILD_SAN) -j $(JOBS)

run: build
	$(BUILD)/artss --scenario $(SCENARIO) $(ARTSS_FLAGS)

# Every test, twice: an optimised build, then a build under AddressSanitizer and
# UndefinedBehaviorSanitizer, where the libFuzzer targets also run for a bounded time.
# The format check keeps the tree in the repository's style.
test: deps-test build build-san
	scripts/check-format.sh
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	cd $(BUILD_SAN) && ctest --output-on-failure -j $(JOBS) -LE nosan

# The optimised build's tests only, for a quick edit-test cycle.
test-fast: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	bench/run.sh $(BUILD)

format:
	clang-format -i $$(git ls-files '*.c' '*.h')

clean:
	rm -rf $(BUILD) $(BUILD_SAN)
