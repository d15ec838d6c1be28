# The README's two commands are `make demo` and `make test`; both set up first if needed.
SHELL := /bin/bash
OUT ?= out/demo

.PHONY: setup test unit rostest demo models benchmarks clean
setup:
	@bash scripts/setup.sh

test: setup
	@source scripts/env.sh && python -m pytest -q test

demo: setup
	@./ingress demo --out $(OUT)

clean:
	rm -rf build .venv out
