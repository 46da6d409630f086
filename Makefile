# Makefile — the one entry point.  See README.md for the targets.
#   make figures | verify | test | bench | point MU=.. P=.. | packing MU=.. P=.. R=..
#   make status | log | cost | docs | clean   SCENE=<name> selects pipeline/scenes/<name>.scene
SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DELETE_ON_ERROR:
.SUFFIXES:
MAKEFLAGS += --no-builtin-rules --no-builtin-variables
# Recipes are not echoed: every step prints its own one-line report
# (pipeline/run_step.sh), and a run with nothing to do prints nothing.
# V=1 shows every command as Make runs it.
ifneq ($(V),1)
  MAKEFLAGS += --silent
endif
.DEFAULT_GOAL := all

SCENE ?= default
BUILD ?= build

include pipeline/build.mk
include pipeline/tests.mk
-include pipeline/scene.mk
-include pipeline/results.mk
-include pipeline/ledger.mk
-include pipeline/cost.mk
-include pipeline/docs.mk
-include pipeline/protocol.mk
-include pipeline/marginal.mk
-include pipeline/branches.mk
-include pipeline/budget.mk
-include pipeline/hardening.mk
-include pipeline/bench.mk

.PHONY: all clean
all: tools

clean:
	rm -rf $(BUILD)
