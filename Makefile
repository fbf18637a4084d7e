# ARTSS top-level commands. `make run` and `make test` are the two a new user needs; both install
# whatever Debian packages are missing first (scripts/deps.sh), then build with CMake.

BUILD       ?= build
BUILD_SAN   ?= build-san
JOBS        ?= $(shell nproc 2>/dev/null || echo 2)
SCENARIO    ?= data/scenarios/default.yaml
ARTSS_FLAGS ?=

.PHONY: all deps deps-test web build build-san run test test-fast bench fuzz format clean \
        first-user install package

# Where `make install` puts ARTSS (GNUInstallDirs layout under PREFIX; DESTDIR for staging).
PREFIX      ?= /usr/local

# The web console's users file (make run creates a first instructor when it has none).
USERS       ?= artss.users
WEB_STAMP   := web/node_modules/.package-lock.json

all: build

deps:
	@scripts/deps.sh

deps-test:
	@scripts/deps.sh --test

# The stamp is the generated Makefile, which exists only after a configure that succeeded, so a
# failed configure is retried rather than taken as done.
$(BUILD)/Makefile:
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo

# The browser side: npm packages exactly as web/package-lock.json pins them, then one esbuild run.
$(WEB_STAMP): web/package.json web/package-lock.json
	cd web && npm ci --no-audit --no-fund
	@touch $@

web: deps $(WEB_STAMP)
	cd web && node build.mjs && node licenses.mjs

build: deps web $(BUILD)/Makefile
	cmake --build $(BUILD) -j $(JOBS)

$(BUILD_SAN)/Makefile:
	CC=clang cmake -S . -B $(BUILD_SAN) -DCMAKE_BUILD_TYPE=Debug -DARTSS_SANITIZE=ON -DARTSS_FUZZ=ON

build-san: deps-test $(BUILD_SAN)/Makefile
	cmake --build $(BUILD_SAN) -j $(JOBS)

# With no users yet, creates the instructor 'admin' with a random password and says so once.
first-user: build
	@if ! grep -q '^[a-z]' $(USERS) 2>/dev/null; then \
	    pw=$$(od -An -N12 -tx1 /dev/urandom | tr -d ' \n'); \
	    echo "$$pw" | $(BUILD)/artss user add admin --role instructor --file $(USERS) --password-stdin && \
	    echo "console: log in at http://127.0.0.1:8080/ as 'admin' with password '$$pw'" && \
	    echo "         (change it: $(BUILD)/artss user passwd admin --file $(USERS))"; \
	else \
	    echo "console: users in $(USERS) (manage them with $(BUILD)/artss user add|remove|passwd NAME)"; \
	fi

run: build first-user
	$(BUILD)/artss --scenario $(SCENARIO) --users $(USERS) $(ARTSS_FLAGS)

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

# Long libFuzzer runs of every parser that takes outside input (FUZZ_SECONDS each, one after the
# other); inputs that add coverage are merged into tests/fuzz/corpus/NAME, for you to commit.
FUZZ_SECONDS ?= 600
fuzz: build-san
	cmake -S . -B $(BUILD_SAN) -DARTSS_FUZZ_LONG_SECONDS=$(FUZZ_SECONDS) >/dev/null
	cmake --build $(BUILD_SAN) --target fuzz

# The optimised build, installed: programs in PREFIX/bin, data and the console page in
# PREFIX/share/artss, docs and man pages, the systemd unit (docs/install.md).
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# The Debian package of the optimised build: $(BUILD)/artss_VERSION-1_ARCH.deb (docs/install.md).
package: deps-test build
	cd $(BUILD) && cpack -G DEB

format:
	clang-format -i $$(git ls-files '*.c' '*.h')

clean:
	rm -rf $(BUILD) $(BUILD_SAN)
