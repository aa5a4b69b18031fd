# Two commands on a fresh Debian 12 machine:
#   make run   installs what is missing, builds, prints the default flight and
#              serves the web page on http://127.0.0.1:$(PORT)
#   make test  installs what is missing and runs every test suite
PORT ?= 8080
JOBS ?= 2
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
DEBIAN_PACKAGES := cmake g++ make libgtest-dev libbenchmark-dev libeigen3-dev nlohmann-json3-dev \
                   emscripten chromium gfortran gnuplot-nox

FUZZ_SECONDS ?= 600
FUZZ_PACKAGES := clang libclang-rt-14-dev

.PHONY: run test deps native wasm web bench plot fuzz clean

deps:
	@need=""; for p in $(DEBIAN_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || need="$$need $$p"; done; \
	command -v npm >/dev/null 2>&1 || need="$$need nodejs npm"; \
	if [ -n "$$need" ]; then echo "installing:$$need"; \
	  export DEBIAN_FRONTEND=noninteractive; $(SUDO) apt-get update -qq && $(SUDO) apt-get install -y -qq $$need; fi
	@if [ -f package-lock.json ] && { [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; }; then \
	  npm ci --no-audit --no-fund; fi

native: deps
	cmake --preset native >/dev/null
	cmake --build --preset native -j$(JOBS)

wasm: deps
	cmake --preset wasm >/dev/null
	cmake --build --preset wasm -j$(JOBS)

web: wasm
	npm run --silent build

test: native web
	npm test
	node tests/e2e/run.mjs
	ctest --preset native -j$(JOBS)

run: native web
	./build/native/core/ascent example default --to build/default-scenario.json
	./build/native/core/ascent simulate build/default-scenario.json
	node tools/serve.mjs --dir dist --port $(PORT)

bench: native web
	./build/native/bench/ascent_bench
	sh bench/oracle_speed.sh
	npm run --silent bench
	npm run --silent bench:web

# libFuzzer with ASan and UBSan on every input path (tests/fuzz); not part of
# `make test`. New inputs go to build/fuzz/corpus, defects to build/fuzz/findings.
fuzz: native
	@need=""; for p in $(FUZZ_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || need="$$need $$p"; done; \
	if [ -n "$$need" ]; then echo "installing:$$need"; \
	  export DEBIAN_FRONTEND=noninteractive; $(SUDO) apt-get update -qq && $(SUDO) apt-get install -y -qq $$need; fi
	cmake --preset fuzz >/dev/null
	cmake --build --preset fuzz -j$(JOBS)
	sh tools/fuzz_seeds.sh build/fuzz/seeds build/native/core/ascent
	mkdir -p build/fuzz/corpus build/fuzz/findings
	./build/fuzz/tests/fuzz/fuzz_inputs build/fuzz/corpus build/fuzz/seeds -artifact_prefix=build/fuzz/findings/ \
	  -max_total_time=$(FUZZ_SECONDS) -timeout=20 -max_len=12000 -rss_limit_mb=4096

plot: native
	tools/plot_default.sh build/plots/default_flight.png

clean:
	rm -rf build dist
