# scene.mk — the Make graph of one scene:
#   scene -> packings -> per-packing stats -> per-point stats -> scene tables
#   -> p->0 extrapolation -> mu scaling -> figures -> verify
# Every packing path names its point: $(OUT)/points/mu_<mu>/p_<p>/r<NN>.h5.
# A point's packings depend on its stamp (the physics of that point, rewritten
# only when it changes) and on the simulator stamp (a hash of the sources the
# simulator is built from), so editing one point or the analysis code reruns
# only what depends on it.
BIN        := $(BUILD)/bin
SCENE_FILE := pipeline/scenes/$(SCENE).scene
DATA       ?= $(BUILD)
OUT        := $(DATA)/$(SCENE)
EVENTS     := $(OUT)/events.jsonl
STEP        = pipeline/run_step.sh $(EVENTS)
# SLURM=1: each packing is one SLURM job (pipeline/slurm-submit.sh); the
# cheap analysis steps stay local.
LAUNCH     := $(if $(filter 1,$(SLURM)),pipeline/slurm-submit.sh,)

ifeq ($(wildcard $(SCENE_FILE)),)
  $(error SCENE=$(SCENE): no scene file $(SCENE_FILE) (scenes: $(notdir $(basename $(wildcard pipeline/scenes/*.scene)))))
endif

# The grid, generated from the scene (Make restarts after remaking it).
-include $(OUT)/grid.mk
$(OUT)/grid.mk: $(SCENE_FILE) $(BIN)/jam_scene
	mkdir -p $(@D)
	$(BIN)/jam_scene grid $< > $@.tmp && mv $@.tmp $@

# The simulator's identity: its own sources, not the analysis code's.
ANALYSIS_SRC := $(wildcard src/lib/contact_stats.* src/lib/point_stats.* src/lib/fits.* src/lib/tsv.* \
                  src/lib/p0fit.* src/lib/mulaw.* src/lib/verdict.*)
SIM_SRC      := $(filter-out $(ANALYSIS_SRC),$(sort $(wildcard src/lib/*.[ch]))) src/tools/jam_simulate.c
SIM_STAMP    := $(BUILD)/stamps/simulator.sha
$(SIM_STAMP): $(SIM_SRC) pipeline/build.mk | $(BIN)/jam_simulate
	mkdir -p $(@D)
	cat $(SIM_SRC) pipeline/build.mk | sha256sum > $@.tmp
	cmp -s $@.tmp $@ && rm $@.tmp || mv $@.tmp $@

pt = $(OUT)/points/mu_$(1)/p_$(2)
POINT_DIRS := $(foreach m,$(SCENE_MUS),$(foreach p,$(SCENE_PS),$(call pt,$(m),$(p))))

# One point: stamp, packings, per-packing stats, per-point aggregate.
define point_rules
$(1)/stamp.txt: $(SCENE_FILE) $(BIN)/jam_scene
	mkdir -p $(1)
	$(BIN)/jam_scene stamp $(SCENE_FILE) $(2) $(3) > $$@.tmp
	cmp -s $$@.tmp $$@ && rm $$@.tmp || mv $$@.tmp $$@

$(SCENE_REALIZATIONS:%=$(1)/r%.h5): $(1)/r%.h5: $(1)/stamp.txt $(SIM_STAMP)
	$(STEP) jam_simulate $$@ -- $(LAUNCH) $(BIN)/jam_simulate --scene $(SCENE_FILE) --mu $(2) --p $(3) \
	  --realization $$* -o $$@ --checkpoint $$@.ckpt --event-log $(EVENTS) --quiet \
	  || { rc=$$$$?; [ $$$$rc -eq 6 ] || exit $$$$rc; echo "warning: $$@ did not converge (kept, flagged)" >&2; }

$(SCENE_REALIZATIONS:%=$(1)/r%.stats.h5): $(1)/r%.stats.h5: $(1)/r%.h5 $(BIN)/jam_extract
	$(STEP) jam_extract $$@ -- $(BIN)/jam_extract $$< -o $(1)/r$$*.stats.h5 --tsv $(1)/r$$*.stats.tsv --realization $$*
$(SCENE_REALIZATIONS:%=$(1)/r%.stats.tsv): $(1)/r%.stats.tsv: $(1)/r%.stats.h5
	@test -f $$@ || { echo "$$@ missing: remove $$< and rerun" >&2; exit 1; }

$(1)/point.tsv $(1)/cm.tsv $(1)/scatter.tsv &: $(foreach r,$(SCENE_REALIZATIONS),$(1)/r$(r).stats.h5) $(BIN)/jam_aggregate
	$(STEP) jam_aggregate $(1)/point.tsv -- $(BIN)/jam_aggregate -o $(1)/point.tsv --cm $(1)/cm.tsv \
	  --scatter $(1)/scatter.tsv $(foreach r,$(SCENE_REALIZATIONS),$(1)/r$(r).stats.h5)
endef
$(foreach m,$(SCENE_MUS),$(foreach p,$(SCENE_PS),$(eval $(call point_rules,$(call pt,$(m),$(p)),$(m),$(p)))))

# Scene tables.
$(OUT)/points.tsv: $(POINT_DIRS:%=%/point.tsv) $(BIN)/jam_tsvcat
	$(STEP) jam_tsvcat $@ -- $(BIN)/jam_tsvcat -o $@ $(POINT_DIRS:%=%/point.tsv)
$(OUT)/realizations.tsv: $(foreach d,$(POINT_DIRS),$(SCENE_REALIZATIONS:%=$(d)/r%.stats.tsv)) $(BIN)/jam_tsvcat
	$(STEP) jam_tsvcat $@ -- $(BIN)/jam_tsvcat -o $@ $(foreach d,$(POINT_DIRS),$(SCENE_REALIZATIONS:%=$(d)/r%.stats.tsv))
# p -> 0 fits (src/lib/p0fit.h).  zero.tsv: the range rule, fixed in
# advance for every scene (the longest run of lowest pressures, >= 3, that the
# law fits); the verdict is taken on it.  zero_all.tsv (every pressure) and
# zero_p5e-4.tsv (every pressure <= 5e-4) show how much the range matters:
# jam_verify prints them next to the rule, it does not count them.
# (grid.mk carries extrapolate_p_max, a user's bound on the candidates of the
# rule: a scene edit reruns these cheap steps.)
ZERO_ARGS_      := --range rule --p-max $(SCENE_EXTRAP_P_MAX)
ZERO_ARGS__all  := --range all
ZERO_ARGS__p5e-4 := --range all --p-max 5e-4
ZERO_VARIANTS   := _all _p5e-4
define zero_rules
$(OUT)/zero$(1).tsv: $(OUT)/points.tsv $(OUT)/realizations.tsv $(OUT)/grid.mk $(BIN)/jam_extrapolate
	$$(STEP) jam_extrapolate $$@ -- $(BIN)/jam_extrapolate --points $(OUT)/points.tsv \
	  --realizations $(OUT)/realizations.tsv --law $(SCENE_LAW) $(ZERO_ARGS_$(1)) -o $$@
$(OUT)/muscale$(1).tsv: $(OUT)/zero$(1).tsv $(BIN)/jam_muscale
	$$(STEP) jam_muscale $$@ -- $(BIN)/jam_muscale --zero $$< -o $$@
endef
$(eval $(call zero_rules,))
$(foreach v,$(ZERO_VARIANTS),$(eval $(call zero_rules,$(v))))
ALT_TABLES := $(foreach v,$(ZERO_VARIANTS),$(OUT)/zero$(v).tsv $(OUT)/muscale$(v).tsv)

TABLES := $(OUT)/points.tsv $(OUT)/realizations.tsv $(OUT)/zero.tsv $(OUT)/muscale.tsv $(ALT_TABLES)

# Figures: each script reads only tables.  Fig. 2 is drawn at the paper's
# p = 2e-5 when the scene has it, else at the scene's lowest pressure.
FIGDIR   := $(OUT)/figures
FIG_DEPS := figures/common.gp figures/distinct.gp figures/header.gp
FIG2_P   := $(if $(filter 2e-5,$(SCENE_PS)),2e-5,$(lastword $(SCENE_PS)))
FIG2_SC_MUS := $(filter 0.001 0.316 1,$(SCENE_MUS))
FIG2_SC_MUS := $(if $(FIG2_SC_MUS),$(FIG2_SC_MUS),$(wordlist 1,3,$(SCENE_MUS)))
FIG2_CM_MUS := $(filter 1 0.316 0.1 0.0316 0.01 0.00316 0.001,$(SCENE_MUS))
FIG2_CM_MUS := $(if $(FIG2_CM_MUS),$(FIG2_CM_MUS),$(SCENE_MUS))
FIG2_IN  := $(foreach m,$(sort $(FIG2_SC_MUS) $(FIG2_CM_MUS)),$(call pt,$(m),$(FIG2_P))/scatter.tsv $(call pt,$(m),$(FIG2_P))/cm.tsv)

$(FIGDIR):
	mkdir -p $@
$(FIGDIR)/fig1.pdf $(FIGDIR)/fig1.png &: figures/fig1.gp $(FIG_DEPS) $(OUT)/points.tsv $(OUT)/zero.tsv | $(FIGDIR)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig1 $(OUT)/points.tsv $(OUT)/zero.tsv 3e-4
$(FIGDIR)/fig2.pdf $(FIGDIR)/fig2.png &: figures/fig2.gp $(FIG_DEPS) $(FIG2_IN) | $(FIGDIR)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig2 \
	  "$(foreach m,$(FIG2_SC_MUS),$(m):$(call pt,$(m),$(FIG2_P))/scatter.tsv)" \
	  "$(foreach m,$(FIG2_CM_MUS),$(m):$(call pt,$(m),$(FIG2_P))/cm.tsv)" $(FIG2_P)
$(FIGDIR)/fig3.pdf $(FIGDIR)/fig3.png &: figures/fig3.gp $(FIG_DEPS) $(OUT)/points.tsv $(OUT)/zero.tsv | $(FIGDIR)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig3 $(OUT)/points.tsv $(OUT)/zero.tsv
$(FIGDIR)/fig4.pdf $(FIGDIR)/fig4.png &: figures/fig4.gp $(FIG_DEPS) $(OUT)/zero.tsv $(OUT)/muscale.tsv | $(FIGDIR)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig4 $(OUT)/zero.tsv $(OUT)/muscale.tsv

FIGURES := $(foreach f,1 2 3 4,$(FIGDIR)/fig$(f).pdf $(FIGDIR)/fig$(f).png)

.PHONY: figures fig1 fig2 fig3 fig4 tables verify point packing status log
figures: $(FIGURES)
fig1 fig2 fig3 fig4: fig%: $(FIGDIR)/fig%.pdf
tables: $(TABLES)

# The verdict table (paper_targets/README.md), also as $(OUT)/verify.tsv;
# VERIFY_STRICT=1 fails on UNRESOLVED and NOT CHECKED too.
verify: $(TABLES) $(BIN)/jam_verify
	$(BIN)/jam_verify --targets paper_targets/targets.tsv --points $(OUT)/points.tsv \
	  --zero $(OUT)/zero.tsv --muscale $(OUT)/muscale.tsv \
	  $(foreach v,$(ZERO_VARIANTS),--alt $(patsubst _%,%,$(v))=$(OUT)/zero$(v).tsv,$(OUT)/muscale$(v).tsv) \
	  --tsv $(OUT)/verify.tsv $(if $(filter 1,$(VERIFY_STRICT)),--strict)

# make point MU=.. P=..: rerun that point's packings and what depends on them.
point:
	@[ -n "$(MU)" ] && [ -n "$(P)" ] || { echo "usage: make point MU=<mu> P=<p> [SCENE=..]" >&2; exit 2; }
	@$(BIN)/jam_scene stamp $(SCENE_FILE) $(MU) $(P) > /dev/null
	rm -f $(addprefix $(call pt,$(MU),$(P))/,r*.h5 r*.stats.* point.tsv cm.tsv scatter.tsv)
	$(MAKE) --no-print-directory SCENE=$(SCENE) BUILD=$(BUILD) DATA=$(DATA) $(call pt,$(MU),$(P))/point.tsv
	$(MAKE) --no-print-directory SCENE=$(SCENE) BUILD=$(BUILD) DATA=$(DATA) figures

# make packing MU=.. P=.. R=..: a picture of one packing.
PK = $(call pt,$(MU),$(P))/r$(R)
packing:
	@[ -n "$(MU)" ] && [ -n "$(P)" ] && [ -n "$(R)" ] || { echo "usage: make packing MU=<mu> P=<p> R=<NN>" >&2; exit 2; }
	$(MAKE) --no-print-directory SCENE=$(SCENE) BUILD=$(BUILD) DATA=$(DATA) $(PK).png
$(OUT)/points/%.disks.tsv $(OUT)/points/%.contacts.tsv: $(OUT)/points/%.h5 $(BIN)/jam_packing_tsv
	$(BIN)/jam_packing_tsv $< --disks $(OUT)/points/$*.disks.tsv --contacts $(OUT)/points/$*.contacts.tsv
$(OUT)/points/%.png $(OUT)/points/%.pdf: $(OUT)/points/%.disks.tsv $(OUT)/points/%.contacts.tsv figures/packing.gp $(FIG_DEPS)
	gnuplot -c figures/packing.gp $(OUT)/points/$* $(OUT)/points/$*.disks.tsv $(OUT)/points/$*.contacts.tsv

status: $(BIN)/jam_log
	@$(BIN)/jam_log status --events $(EVENTS) --expect $(words $(foreach d,$(POINT_DIRS),$(SCENE_REALIZATIONS)))
log: $(BIN)/jam_log
	@$(BIN)/jam_log summary --events $(EVENTS)

# Keep every intermediate (packings above all).
.SECONDARY:
