# marginal.mk — `make marginal`: which of the project's choices set the
# distance to the generalised isostaticity line d = z - 3 - n_m (issue 21;
# docs/STUDIES.md, "The marginal line").  Study scenes, each run through the
# scene graph (one sub-make per scene, pipeline/scene.mk, as make protocol):
#   screen   N = 500, mu = 0.01 0.1 0.316, p = 2e-5 5e-6, 8 realizations:
#            marginal_default and one scene per change from it, alone and
#            combined (MARGINAL_SCREEN); all share the default seed, so every
#            variant is paired with marginal_default realization by
#            realization
#   confirm  N = 1000, the paper's six pressures, mu = 0.1: the default
#            and the literal protocol (MARGINAL_CONFIRM), each with its own
#            p -> 0 limit (zero.tsv), paired with marginal_n1000_default
#   size     (MARGINAL_SIZE=1, or the goal marginal-size) N = 2000 and
#            4000, mu = 0.1, p = 2e-5, 16 realizations, default and literal,
#            paired by N with marginal_n<N>_default; `make marginal-size`
#            makes only these: marginal_size.tsv (their pair rows),
#            marginal_size_realizations.tsv (n_m per packing,
#            pipeline/marginal_size.sh) and the histograms of n_m per
#            realization (figures/marginal_size.gp)
# -> $(DATA)/marginal/<scene>.tsv: jam_protocol_table of the scene against its
#    reference (the reference's rows first, then the scene's, with the paired
#    differences), <scene>_zero.tsv for the confirm scenes;
#    marginal.tsv: the variants' rows of all of them, a scene column first
#    (pipeline/marginal_table.sh), the input of docs/STUDIES.md.
# `make marginal-plan` first: the predicted CPU (pipeline/protocol_plan.sh).
# MARGINAL_SCENE_DIR (default pipeline/scenes): where the scenes are read.

MARGINAL_SCENE_DIR ?= pipeline/scenes
MARGINAL_REF       := marginal_default
MARGINAL_SCREEN    := marginal_rescale0 marginal_dash marginal_accel marginal_dash_accel marginal_dragoff \
                      marginal_literal marginal_literal_z0p5
MARGINAL_CONFIRM_REF := marginal_n1000_default
MARGINAL_CONFIRM   := marginal_n1000_literal
ifneq ($(filter marginal-size publish-marginal-size,$(MAKECMDGOALS)),)
  MARGINAL_SIZE := 1
endif
MARGINAL_SIZE_N    := $(if $(filter 1,$(MARGINAL_SIZE)),2000 4000)
# the size series: each N's default (the reference) and literal scene
MARGINAL_SIZE_VARIANTS := $(foreach n,$(MARGINAL_SIZE_N),marginal_n$(n)_literal)
MARGINAL_SIZE_SCENES   := $(foreach n,$(MARGINAL_SIZE_N),marginal_n$(n)_default marginal_n$(n)_literal)
# every scene once, each reference before its variants, in the order the
# sub-makes run in: what the decision needs first (the default and the
# literal protocol, screened, then confirmed at N = 1000), then each change
# alone
MARGINAL_SCENES    := $(MARGINAL_REF) marginal_literal $(MARGINAL_CONFIRM_REF) $(MARGINAL_CONFIRM) \
                      $(filter-out marginal_literal,$(MARGINAL_SCREEN)) \
                      $(MARGINAL_SIZE_SCENES)
MARGINAL_DIR       := $(DATA)/marginal

.PHONY: marginal marginal-plan marginal-always
marginal_submake = +$(MAKE) --no-print-directory SCENE=$* SCENE_FILE=$(MARGINAL_SCENE_DIR)/$*.scene \
  BUILD=$(BUILD) DATA=$(DATA) STUDY_SUB=1 $@
ifndef STUDY_SUB
MARGINAL_ZERO := $(filter-out $(OUT)/zero.tsv,$(call pzero,$(MARGINAL_SCENES)))
marginal-always:
$(MARGINAL_ZERO): $(DATA)/%/zero.tsv: marginal-always | $(TOOLS) $(SIM_STAMP)
	$(marginal_submake)
ifneq ($(filter marginal,$(MAKECMDGOALS)),)
  $(call protocol_order,$(MARGINAL_SCENES))
endif
endif

$(MARGINAL_DIR):
	mkdir -p $@

# marginal_pair SCENE, REF, OPTIONS: the scene against its reference
define marginal_pair
$(MARGINAL_DIR)/$(1).tsv: $(call pzero,$(2) $(1)) $(PROTOCOL_TABLE) | $(MARGINAL_DIR)
	pipeline/run_step.sh $(MARGINAL_DIR)/events.jsonl protocol_table $$@ -- \
	  $(PROTOCOL_TABLE) -o $$@ $(3) $(call pdirs,$(2) $(1))
endef
$(foreach s,$(MARGINAL_SCREEN),$(eval $(call marginal_pair,$(s),$(MARGINAL_REF),)))
$(foreach s,$(MARGINAL_CONFIRM),$(eval $(call marginal_pair,$(s),$(MARGINAL_CONFIRM_REF),--zero $(MARGINAL_DIR)/$(s)_zero.tsv)))
$(foreach s,$(MARGINAL_CONFIRM),$(eval $(MARGINAL_DIR)/$(s)_zero.tsv: | $(MARGINAL_DIR)/$(s).tsv))

$(foreach n,$(MARGINAL_SIZE_N),$(eval $(call marginal_pair,marginal_n$(n)_literal,marginal_n$(n)_default,)))

MARGINAL_PAIRS := $(foreach s,$(MARGINAL_SCREEN) $(MARGINAL_CONFIRM) $(MARGINAL_SIZE_VARIANTS),\
                    $(MARGINAL_DIR)/$(s).tsv)
$(MARGINAL_DIR)/marginal.tsv: $(MARGINAL_PAIRS) pipeline/marginal_table.sh
	pipeline/marginal_table.sh $@ $(MARGINAL_PAIRS)

# the figure: d per screen variant under three counting rules, a panel per
# (p, mu) of the screen (MARGINAL_FIG_MUS, MARGINAL_FIG_PS: the test's own)
MARGINAL_FIG_SCENES ?= default literal literal_z0p5 rescale0 dash accel dash_accel dragoff
MARGINAL_FIG_MUS    ?= 0.01 0.1 0.316
MARGINAL_FIG_PS     ?= 2e-5 5e-6
$(MARGINAL_DIR)/marginal.pdf $(MARGINAL_DIR)/marginal.png &: figures/marginal.gp figures/common.gp $(MARGINAL_DIR)/marginal.tsv
	pipeline/run_step.sh $(MARGINAL_DIR)/events.jsonl gnuplot $(MARGINAL_DIR)/marginal.pdf -- \
	  gnuplot -c $< $(MARGINAL_DIR)/marginal $(MARGINAL_DIR)/marginal.tsv "$(MARGINAL_FIG_SCENES)" \
	  "$(MARGINAL_FIG_MUS)" "$(MARGINAL_FIG_PS)"

MARGINAL_OUTPUTS := $(MARGINAL_DIR)/marginal.tsv $(MARGINAL_DIR)/marginal.pdf $(MARGINAL_DIR)/marginal.png $(MARGINAL_PAIRS) \
                    $(foreach s,$(MARGINAL_CONFIRM),$(MARGINAL_DIR)/$(s)_zero.tsv)
marginal: $(MARGINAL_OUTPUTS)

# make marginal-cone: how the contacts on the Coulomb cone are lost, N = 250
# against 2000 (MARGINAL_CONE_N), mu = 0.1, p = 2e-5, realization 00 of the
# default and the literal protocol: jam_simulate --cone-trace (every 100
# steps) on a copy of each scene with only n, mu_list, p_list and
# realizations replaced, then pipeline/cone_summary.sh -> cone.tsv.
# cone_trace SCENE,MU,P: realization 0 of SCENE at (MU, P) simulated with a
# cone trace every 100 steps into the target ($@, NAME.cone.tsv), its
# packing NAME.h5 and its events in the folder's events.jsonl.
cone_trace = pipeline/run_step.sh $(@D)/events.jsonl jam_simulate $(@:.cone.tsv=.h5) -- \
  $(BIN)/jam_simulate --scene $(1) --mu $(2) --p $(3) --realization 0 -o $(@:.cone.tsv=.h5) --quiet \
  --cone-trace $@ --cone-every 100 --event-log $(@D)/events.jsonl
MARGINAL_CONE_N   ?= 250 2000
MARGINAL_CONE_DIR := $(MARGINAL_DIR)/cone
MARGINAL_CONE_RUNS := $(foreach n,$(MARGINAL_CONE_N),$(foreach v,default literal,n$(n)_$(v)))
$(MARGINAL_CONE_DIR):
	mkdir -p $@
$(MARGINAL_CONE_RUNS:%=$(MARGINAL_CONE_DIR)/%.cone.tsv): $(MARGINAL_CONE_DIR)/%.cone.tsv: | $(MARGINAL_CONE_DIR) $(BIN)/jam_simulate
	n=$$(echo $* | sed 's/^n\([0-9]*\)_.*/\1/'); v=$$(echo $* | sed 's/^n[0-9]*_//'); \
	sed -e "s/^n = .*/n = $$n/" -e 's/^mu_list = .*/mu_list = 0.1/' -e 's/^p_list = .*/p_list = 2e-5/' \
	    -e 's/^realizations = .*/realizations = 1/' $(MARGINAL_SCENE_DIR)/marginal_$$v.scene > $(MARGINAL_CONE_DIR)/$*.scene
	$(call cone_trace,$(MARGINAL_CONE_DIR)/$*.scene,0.1,2e-5)
$(MARGINAL_CONE_DIR)/cone.tsv: $(MARGINAL_CONE_RUNS:%=$(MARGINAL_CONE_DIR)/%.cone.tsv) pipeline/cone_summary.sh
	pipeline/cone_summary.sh $@ --events $(MARGINAL_CONE_DIR)/events.jsonl $(filter %.cone.tsv,$^)
.PHONY: marginal-cone
marginal-cone: $(MARGINAL_CONE_DIR)/cone.tsv

# make marginal-cone-small-mu: the same trace on the paper scene itself at
# mu = 1e-3, where the grid's n_m by the jump falls from about 1 at
# p = 5e-4 to near 0 at 5e-6 (RESULTS.md, "The paper's grid"): realization
# 00 at those two pressures, the grid's own packings (a trace changes no
# packing: tests/e2e/marginal.sh), traced; make
# publish-marginal-cone-small-mu puts cone.tsv into
# results/marginal_cone_small_mu/.
CONE_SMALL_MU_SCENE ?= pipeline/scenes/paper.scene
CONE_SMALL_MU_PS    ?= 5e-6 5e-4
CONE_SMALL_MU_DIR   := $(MARGINAL_DIR)/cone_small_mu
CONE_SMALL_MU_RUNS  := $(CONE_SMALL_MU_PS:%=mu0.001_p%)
$(CONE_SMALL_MU_DIR):
	mkdir -p $@
$(CONE_SMALL_MU_RUNS:%=$(CONE_SMALL_MU_DIR)/%.cone.tsv): $(CONE_SMALL_MU_DIR)/mu0.001_p%.cone.tsv: \
    $(CONE_SMALL_MU_SCENE) | $(CONE_SMALL_MU_DIR) $(BIN)/jam_simulate
	$(call cone_trace,$(CONE_SMALL_MU_SCENE),0.001,$*)
$(CONE_SMALL_MU_DIR)/cone.tsv: $(CONE_SMALL_MU_RUNS:%=$(CONE_SMALL_MU_DIR)/%.cone.tsv) pipeline/cone_summary.sh
	pipeline/cone_summary.sh $@ --events $(CONE_SMALL_MU_DIR)/events.jsonl $(filter %.cone.tsv,$^)
.PHONY: marginal-cone-small-mu publish-marginal-cone-small-mu
marginal-cone-small-mu: $(CONE_SMALL_MU_DIR)/cone.tsv
publish-marginal-cone-small-mu: $(CONE_SMALL_MU_DIR)/cone.tsv
	pipeline/publish_study.sh results/marginal_cone_small_mu $< -- \
	  make -j2 BUILD=$(BUILD) DATA=$(DATA) marginal-cone-small-mu

# make marginal-size: the size series alone (its four scenes, not the screen)
MARGINAL_SIZE_PAIRS  := $(MARGINAL_SIZE_VARIANTS:%=$(MARGINAL_DIR)/%.tsv)
MARGINAL_SIZE_BIN    ?= 0.01
$(MARGINAL_DIR)/marginal_size.tsv: $(MARGINAL_SIZE_PAIRS) pipeline/marginal_table.sh
	pipeline/marginal_table.sh $@ $(MARGINAL_SIZE_PAIRS)
$(MARGINAL_DIR)/marginal_size_realizations.tsv: $(call pzero,$(MARGINAL_SIZE_SCENES)) pipeline/marginal_size.sh | $(MARGINAL_DIR)
	pipeline/marginal_size.sh $@ $(call pdirs,$(MARGINAL_SIZE_SCENES))
$(MARGINAL_DIR)/marginal_size.pdf $(MARGINAL_DIR)/marginal_size.png &: figures/marginal_size.gp figures/common.gp \
    $(MARGINAL_DIR)/marginal_size_realizations.tsv
	pipeline/run_step.sh $(MARGINAL_DIR)/events.jsonl gnuplot $(MARGINAL_DIR)/marginal_size.pdf -- \
	  gnuplot -c $< $(MARGINAL_DIR)/marginal_size $(MARGINAL_DIR)/marginal_size_realizations.tsv \
	  "$(MARGINAL_SIZE_SCENES)" $(MARGINAL_SIZE_BIN)
MARGINAL_SIZE_OUTPUTS := $(addprefix $(MARGINAL_DIR)/,marginal_size.tsv marginal_size_realizations.tsv \
                           marginal_size.pdf marginal_size.png)
.PHONY: marginal-size publish-marginal-size
marginal-size: $(MARGINAL_SIZE_OUTPUTS)
publish-marginal-size: $(MARGINAL_SIZE_OUTPUTS)
	pipeline/publish_study.sh results/marginal_size $(MARGINAL_SIZE_OUTPUTS) -- \
	  make -j2 BUILD=$(BUILD) DATA=$(DATA) marginal-size

.PHONY: publish-marginal
# (the pair tables are in marginal.tsv, row for row: not published twice)
MARGINAL_PUBLISHED := $(filter-out $(MARGINAL_PAIRS),$(MARGINAL_OUTPUTS)) $(MARGINAL_CONE_DIR)/cone.tsv
publish-marginal: $(MARGINAL_PUBLISHED)
	pipeline/publish_study.sh results/marginal $(MARGINAL_PUBLISHED) -- make -j2 BUILD=$(BUILD) DATA=$(DATA) marginal marginal-cone

PROTOCOL_PLAN_JOBS ?= $(shell nproc 2>/dev/null || echo 1)
marginal-plan: $(BIN)/jam_plan
	pipeline/protocol_plan.sh -b $(BIN) -d $(DATA) -s $(MARGINAL_SCENE_DIR) -r $(MARGINAL_REF) \
	  -j $(PROTOCOL_PLAN_JOBS) -- $(MARGINAL_SCENES)
