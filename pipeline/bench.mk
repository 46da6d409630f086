# bench.mk — `make bench`: speed of the simulator next to LAMMPS on the fixed
# jammed systems of tests/bench/states/ (tests/bench/README.md), and steps/CPU
# to converge.
# A benchmark, not a test: it prints numbers (and writes $(BUILD)/bench/results.txt).
.PHONY: bench
bench: $(TOOLS)
	BUILD=$(BUILD) bash tests/bench/run.sh
