# Two commands on a fresh machine (see README.md):
#   make run    build the section FMU and simulate the default case (CSV + plot in out/)
#   make test   every test: lint, Rust unit/integration tests, fmpy/libcosim tests
#   make cosim  the SSP examples (tower-cable, tower-line) in libcosim and fmpy (CSV + plot in out/)
SHELL := /bin/bash
CARGO ?= cargo
PY := .venv/bin/python
FMU := out/IcedSection.fmu
TOWER_FMU := out/SupportTower.fmu
WIND_FMU := out/WindSource.fmu
SPAN_FMU := out/CableSpan.fmu

.PHONY: setup fmu run cosim test test-rust test-python lint bench clean

setup:
	@scripts/setup.sh

fmu: setup
	$(CARGO) build --release -p icedsection-fmu -p icedsection-span-fmu -p icedsection-tower-fmu \
	    -p icedsection-wind-fmu
	$(CARGO) run --release --quiet --bin fmu-pack -- package section \
	    --lib target/release/libicedsection_fmu.so --out $(FMU)
	$(CARGO) run --release --quiet --bin fmu-pack -- package span \
	    --lib target/release/libicedsection_span_fmu.so --out $(SPAN_FMU)
	$(CARGO) run --release --quiet --bin fmu-pack -- package tower \
	    --lib target/release/libicedsection_tower_fmu.so --out $(TOWER_FMU)
	$(CARGO) run --release --quiet --bin fmu-pack -- package wind \
	    --lib target/release/libicedsection_wind_fmu.so --out $(WIND_FMU)

run: fmu
	$(PY) scripts/simulate_default.py $(FMU) out

cosim: fmu
	$(PY) examples/cosim.py out out

lint: setup
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --release -- -D warnings

test-rust: fmu
	ICEDSECTION_FMU=$(abspath $(FMU)) WINDSOURCE_FMU=$(abspath $(WIND_FMU)) \
	    CABLESPAN_FMU=$(abspath $(SPAN_FMU)) $(CARGO) test --workspace --release

test-python: fmu
	ICEDSECTION_FMU=$(abspath $(FMU)) WINDSOURCE_FMU=$(abspath $(WIND_FMU)) \
	    CABLESPAN_FMU=$(abspath $(SPAN_FMU)) $(PY) -m pytest -q tests/python

test: lint test-rust test-python

bench: setup
	$(CARGO) bench --bench doStep
	scripts/bench_stability.sh

clean:
	rm -rf out
