# protocol.mk — `make protocol`: what sets the distance to the marginal line
# d = z - 3 - n_m (issue 15; docs/STUDIES.md, "Protocol study").  Three
# series of study scenes, each run through the scene graph (one sub-make per
# scene, pipeline/scene.mk), a table each (src/tools/jam_protocol_table.c)
# and two figures:
#   rate   omega0 = 0.006 0.02 0.06 0.2 0.6 /t0 at the default drag
#   drag   gamma*t_c = 0.03 0.1 0.3 (one drag throughout) at the default omega0
#          both at mu = 0.01 0.1 1, p = 2e-5 5e-6, N = 500; every scene has
#          the default seed, so differences from protocol_default are paired
#          realization by realization
#   size   N = 250 500 1000 (2000 with PROTOCOL_N2000=1) at the default protocol, mu = 0.01 0.1, the
#          paper's six pressures, and the p -> 0 limit of each (zero.tsv,
#          jam_extrapolate); differences from N = 500 unpaired
# -> $(DATA)/protocol/{rate,drag,size,size_zero}.tsv, {rate,drag}_trend.tsv (per decade),
#    protocol.{pdf,png} (d, phi_+R, z against omega0; d against drag),
#    protocol_size.{pdf,png} (d against 1/N)
# `make protocol-plan` first: the study's predicted CPU (pipeline/protocol_plan.sh,
# jam_plan per scene).  `make protocol-calibrate`: one packing of each rate and
# drag scene at its costliest point, for protocol-plan's cost ratios (the
# packings are the study's own: the full run reuses them).
#
# PROTOCOL_SCENE_DIR (default pipeline/scenes): where the protocol_*.scene
# files are read; tests/e2e/protocol.sh points it at small copies.

PROTOCOL_SCENE_DIR  ?= pipeline/scenes
PROTOCOL_REF        := protocol_default
PROTOCOL_RATE       := protocol_rate0p006 protocol_rate0p02 $(PROTOCOL_REF) protocol_rate0p2 protocol_rate0p6
PROTOCOL_DRAG       := protocol_drag0p03 $(PROTOCOL_REF) protocol_drag0p3
PROTOCOL_SIZE_REF   := protocol_n500
# N = 2000 only with PROTOCOL_N2000=1: it alone costs as much as the rest of
# the study (make protocol-plan PROTOCOL_N2000=1; docs/STUDIES.md)
PROTOCOL_SIZE       := protocol_n250 $(PROTOCOL_SIZE_REF) protocol_n1000 $(if $(filter 1,$(PROTOCOL_N2000)),protocol_n2000)
# every scene once, the reference first (the order the sub-makes run in)
PROTOCOL_SCENES     := $(PROTOCOL_REF) $(filter-out $(PROTOCOL_REF),$(PROTOCOL_RATE) $(PROTOCOL_DRAG)) $(PROTOCOL_SIZE)
PROTOCOL_DIR        := $(DATA)/protocol
PROTOCOL_TABLE      := $(BIN)/jam_protocol_table
# what the tables name: a scene's data folder, the reference first
pdirs = $(foreach s,$(1),$(DATA)/$(s))
# the sub-make's goal for a scene: zero.tsv (its realizations.tsv is made on the way)
pzero = $(foreach s,$(1),$(DATA)/$(s)/zero.tsv)

# One scene's tables by a sub-make of that scene (as the studies of
# pipeline/cost.mk; STUDY_SUB=1: the sub-make reads only scene.mk's rules),
# the scenes one after another in PROTOCOL_SCENES order, each sub-make with
# all job slots.  The chain only when `protocol` is asked for: other goals
# (protocol-calibrate, one scene's own targets) get none.
.PHONY: protocol protocol-plan protocol-calibrate protocol-always
protocol_submake = +$(MAKE) --no-print-directory SCENE=$* SCENE_FILE=$(PROTOCOL_SCENE_DIR)/$*.scene \
  BUILD=$(BUILD) DATA=$(DATA) STUDY_SUB=1 $@
ifndef STUDY_SUB
PROTOCOL_ZERO := $(filter-out $(OUT)/zero.tsv,$(call pzero,$(PROTOCOL_SCENES)))
protocol-always:
$(PROTOCOL_ZERO): $(DATA)/%/zero.tsv: protocol-always | $(TOOLS) $(SIM_STAMP)
	$(protocol_submake)
# protocol_order SCENES: each scene's tables after the previous scene's (also
# used by pipeline/marginal.mk)
protocol_order = $(if $(word 2,$(1)),$(eval $(DATA)/$(word 2,$(1))/zero.tsv: | $(DATA)/$(firstword $(1))/zero.tsv)$(call protocol_order,$(wordlist 2,$(words $(1)),$(1))))
ifneq ($(filter protocol,$(MAKECMDGOALS)),)
  $(call protocol_order,$(PROTOCOL_SCENES))
endif
endif

$(PROTOCOL_DIR):
	mkdir -p $@

# protocol_series NAME, SCENES (the reference first), OPTIONS of jam_protocol_table
define protocol_series
$(PROTOCOL_DIR)/$(1).tsv: $(call pzero,$(2)) $(PROTOCOL_TABLE) | $(PROTOCOL_DIR)
	pipeline/run_step.sh $(PROTOCOL_DIR)/events.jsonl protocol_table $$@ -- \
	  $(PROTOCOL_TABLE) -o $$@ $(3) $(call pdirs,$(2))
endef
$(eval $(call protocol_series,rate,$(PROTOCOL_REF) $(filter-out $(PROTOCOL_REF),$(PROTOCOL_RATE)),))
$(eval $(call protocol_series,drag,$(PROTOCOL_REF) $(filter-out $(PROTOCOL_REF),$(PROTOCOL_DRAG)),))
$(eval $(call protocol_series,size,$(PROTOCOL_SIZE_REF) $(filter-out $(PROTOCOL_SIZE_REF),$(PROTOCOL_SIZE)),--unpaired --zero $(PROTOCOL_DIR)/size_zero.tsv))
# per decade of the varied parameter (src/studies/protocol_trend.h)
PROTOCOL_TREND := $(BIN)/jam_protocol_trend
$(PROTOCOL_DIR)/rate_trend.tsv: $(PROTOCOL_DIR)/rate.tsv $(PROTOCOL_TREND)
	pipeline/run_step.sh $(PROTOCOL_DIR)/events.jsonl protocol_trend $@ -- $(PROTOCOL_TREND) -o $@ --x omega0 $<
$(PROTOCOL_DIR)/drag_trend.tsv: $(PROTOCOL_DIR)/drag.tsv $(PROTOCOL_TREND)
	pipeline/run_step.sh $(PROTOCOL_DIR)/events.jsonl protocol_trend $@ -- $(PROTOCOL_TREND) -o $@ --x damp_final $<
$(PROTOCOL_DIR)/size_zero.tsv: | $(PROTOCOL_DIR)/size.tsv
	test -f $@ || { echo "$@ missing: remove $(PROTOCOL_DIR)/size.tsv and rerun" >&2; exit 1; }

PROTOCOL_FIG_DEPS := figures/common.gp
$(PROTOCOL_DIR)/protocol.pdf $(PROTOCOL_DIR)/protocol.png &: figures/protocol.gp $(PROTOCOL_FIG_DEPS) \
    $(PROTOCOL_DIR)/rate.tsv $(PROTOCOL_DIR)/drag.tsv
	pipeline/run_step.sh $(PROTOCOL_DIR)/events.jsonl gnuplot $(PROTOCOL_DIR)/protocol.pdf -- \
	  gnuplot -c $< $(PROTOCOL_DIR)/protocol $(PROTOCOL_DIR)/rate.tsv $(PROTOCOL_DIR)/drag.tsv
$(PROTOCOL_DIR)/protocol_size.pdf $(PROTOCOL_DIR)/protocol_size.png &: figures/protocol_size.gp $(PROTOCOL_FIG_DEPS) \
    $(PROTOCOL_DIR)/size.tsv $(PROTOCOL_DIR)/size_zero.tsv
	pipeline/run_step.sh $(PROTOCOL_DIR)/events.jsonl gnuplot $(PROTOCOL_DIR)/protocol_size.pdf -- \
	  gnuplot -c $< $(PROTOCOL_DIR)/protocol_size $(PROTOCOL_DIR)/size.tsv $(PROTOCOL_DIR)/size_zero.tsv

PROTOCOL_OUTPUTS := $(addprefix $(PROTOCOL_DIR)/,rate.tsv drag.tsv size.tsv size_zero.tsv rate_trend.tsv drag_trend.tsv \
                      protocol.pdf protocol.png protocol_size.pdf protocol_size.png)
protocol: $(PROTOCOL_OUTPUTS)

# The study's tables and figures into results/protocol/ (the input of make docs)
.PHONY: publish-protocol
PROTOCOL_PUBLISH_CMD = make -j2 BUILD=$(BUILD) DATA=$(DATA) $(if $(filter 1,$(PROTOCOL_N2000)),PROTOCOL_N2000=1 )protocol
publish-protocol: $(PROTOCOL_OUTPUTS)
	pipeline/publish_study.sh results/protocol $(PROTOCOL_OUTPUTS) -- $(PROTOCOL_PUBLISH_CMD)

# The cost before the run: jam_plan on every scene (the logs of every scene
# run so far under DATA, as `make plan`, and PROTOCOL_PLAN_EVENTS), the
# rate and drag scenes scaled by their measured cost ratio to the reference
# (jam_plan's steps model knows mu, p and N, not omega0 or the drag).
PROTOCOL_PLAN_EVENTS ?=
PROTOCOL_PLAN_JOBS   ?= $(shell nproc 2>/dev/null || echo 1)
protocol-plan: $(BIN)/jam_plan
	pipeline/protocol_plan.sh -b $(BIN) -d $(DATA) -s $(PROTOCOL_SCENE_DIR) -r $(PROTOCOL_REF) \
	  -j $(PROTOCOL_PLAN_JOBS) $(addprefix -e ,$(PROTOCOL_PLAN_EVENTS)) -- $(PROTOCOL_SCENES)

# protocol-calibrate: r00 at mu = 0.1, p = 5e-6 (the costliest point of the
# N = 500 scenes) of the reference and of every rate and drag scene.
PROTOCOL_CALIBRATE_POINT := points/mu_0.1/p_5e-6/r00.h5
PROTOCOL_CALIBRATE := $(foreach s,$(PROTOCOL_REF) $(filter-out $(PROTOCOL_REF),$(PROTOCOL_RATE) $(PROTOCOL_DRAG)),$(DATA)/$(s)/$(PROTOCOL_CALIBRATE_POINT))
ifndef STUDY_SUB
$(filter-out $(OUT)/%,$(PROTOCOL_CALIBRATE)): $(DATA)/%/$(PROTOCOL_CALIBRATE_POINT): protocol-always | $(TOOLS) $(SIM_STAMP)
	$(protocol_submake)
endif
protocol-calibrate: $(PROTOCOL_CALIBRATE)
