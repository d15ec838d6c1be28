# The README's two commands are `make demo` and `make test`; both set up first if needed.
SHELL := /bin/bash
OUT ?= out/demo

.PHONY: setup test demo run models benchmarks soak clean
setup:
	@bash scripts/setup.sh

# Lint first (ruff, configured in pyproject.toml), then every test.
test: setup
	@source scripts/env.sh && ruff check src nodes test scripts && python -m pytest -q test

demo: setup
	@./ingress demo --out $(OUT)

# Rebuilds the shipped checkpoints from nothing: render the corpus (varied look), train both networks, measure them, calibrate
# the grounding probabilities and the ask threshold on val, and show that threshold in docs/NODES.md.
CORPUS ?= data/corpus
models: setup
	./ingress dataset --scenes 1600 --seed 1 --look varied --out $(CORPUS) --workers 2
	./ingress train slstm --data $(CORPUS) --out models/slstm.pt --fresh
	./ingress train rlstm --data $(CORPUS) --slstm models/slstm.pt --out models/rlstm.pt --fresh
	./ingress model-report --data $(CORPUS) --out models/README.md
	./ingress calibrate --data $(CORPUS) --out models/calibration.json --write-config
	@source scripts/env.sh && python scripts/nodes_doc.py  # docs/NODES.md shows the ask_below just written

# Grounding accuracy, disambiguation and latency (+ the arm's figures) into docs/BENCHMARKS.md.
benchmarks: setup
	./ingress benchmarks --out docs/BENCHMARKS.md
	./ingress bench-pick --scenes 200 --json docs/figures/bench_pick.json
	./ingress bench-pick --scenes 200 --first-seed 9000 --json docs/figures/bench_pick_fresh.json
	./ingress bench-pick --from-json docs/figures/bench_pick.json docs/figures/bench_pick_fresh.json --report docs/BENCHMARKS.md

# Reliability: 10,000 fuzzed /ingress/ground requests against the real node (crashes, internal errors, RSS growth,
# latency and accuracy of the good ones) into the Reliability section of docs/BENCHMARKS.md. ~20 min.
soak: setup
	./ingress soak --requests 10000 --report docs/BENCHMARKS.md

# The whole stack, interactive: talk to it with ./ingress chat (or say) in another terminal, or an Echo Dot.
run: setup
	@source scripts/env.sh && roslaunch ingress_ros1 ingress.launch scene_spec_file:=$(CURDIR)/config/demo_scene.json

clean:
	rm -rf build .venv out
