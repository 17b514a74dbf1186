# Skytrace — the two commands: `make demo` and `make test`.
# Both install missing Debian packages, configure and build first.

BUILD_DIR ?= build
JOBS      ?= $(shell nproc 2>/dev/null || echo 2)
SKYTRACE  := $(BUILD_DIR)/app/skytrace
DEMO_OUT  ?= demo-report
FUZZ_SECONDS ?= 600

.PHONY: all deps configure build test demo clean bench fuzz

all: build

deps:
	@bash packaging/install-deps.sh

# SKYTRACE_WERROR=ON (set by .ci/run) makes compiler warnings errors.
configure: deps
	@cmake --preset default -DSKYTRACE_WERROR=$${SKYTRACE_WERROR:-OFF} >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) --parallel $(JOBS)

test: build
	@cd $(BUILD_DIR) && QT_QPA_PLATFORM=offscreen ctest --output-on-failure --parallel $(JOBS)

demo: build
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
		echo "Opening the demo experiment in Skytrace…"; \
		$(SKYTRACE) --demo; \
	else \
		QT_QPA_PLATFORM=offscreen $(SKYTRACE) --headless --demo --strategies --out $(DEMO_OUT) && \
		echo "No display: the headless report of the demo is in ./$(DEMO_OUT)/ (report.json, points.csv, tables, strategies, figures)"; \
	fi

bench: build
	@for b in $(BUILD_DIR)/tests/bench/bench_*; do [ -x "$$b" ] && "$$b" --benchmark_min_time=0.2; done

# libFuzzer harnesses (clang), FUZZ_SECONDS each, in build-fuzz/ (tests/fuzz/run.sh).
fuzz: deps
	@JOBS=$(JOBS) bash tests/fuzz/run.sh $(FUZZ_SECONDS)

clean:
	@rm -rf $(BUILD_DIR) $(DEMO_OUT)
