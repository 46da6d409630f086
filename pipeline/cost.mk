# cost.mk — two studies of the protocol, each a few small study scenes run
# through the scene graph (one sub-make per scene), a table and a figure:
#   make cost      accuracy vs cost: the stopping rule (tol_force, tol_ke,
#                  hold_steps: loose / default / tight) and the time step
#                  (dt_fraction 0.04 / 0.02 / 0.01) at mu = 1e-3 and 0.1,
#                  p = 2e-5, N = 500, 16 realizations (paired: enough that the
#                  differences resolve a third of the paper's error bars;
#                  docs/STUDIES.md, 'The error budget')
#                  -> $(DATA)/cost/cost.tsv, cost.pdf, cost.png (DATA = build)
#   make damping   the damping protocol (default, weak, strong, late switch,
#                  x3, /3) at mu = 0.01 .. 1e3, p = 2e-5, N = 500, 3 realizations
#                  -> $(DATA)/damping/damping.tsv, damping.pdf, damping.png
# Scenes: pipeline/scenes/cost_*.scene, pipeline/scenes/damping_*.scene.
# Columns of the tables: jam_study_table cost | damping (src/tools/jam_study_table.c,
# over src/studies/study.c; jam_study_table --help).

# SERIES:SCENE:REFERENCE — each level of a series and the level it is
# compared with (the most expensive one of that series).  All cost scenes
# share seeds, so a stopping-rule level is the same trajectory as its
# reference, stopped earlier: the paired difference is the stopping error.
COST_SERIES := tol:cost_loose:cost_tight tol:cost_default:cost_tight tol:cost_tight:cost_tight \
               dt:cost_dt04:cost_dt01 dt:cost_default:cost_dt01 dt:cost_dt01:cost_dt01
COST_SCENES := cost_loose cost_default cost_tight cost_dt04 cost_dt01
# The first damping scene is the reference the others are compared with.
DAMP_SCENES := damping_default damping_weak damping_strong damping_late damping_d3 damping_x3

# Every study variant with the scene it is compared with, VARIANT:REFERENCE
# (a reference's row against itself left out).  `make study-pairs` prints
# them for tests/e2e/study_scenes.sh, which fails where a variant's physics
# equals its reference's (the row would measure the reference twice).
level_pair  = $(word 2,$(subst :, ,$(1))):$(word 3,$(subst :, ,$(1)))
STUDY_PAIRS := $(foreach l,$(COST_SERIES),$(if $(filter-out $(word 2,$(subst :, ,$(l))),$(word 3,$(subst :, ,$(l)))),$(call level_pair,$(l)))) \
               $(addsuffix :$(firstword $(DAMP_SCENES)),$(wordlist 2,$(words $(DAMP_SCENES)),$(DAMP_SCENES)))
.PHONY: study-pairs
study-pairs:
	echo $(STUDY_PAIRS)

# Scene outputs live under $(DATA) (pipeline/scene.mk; default $(BUILD)).
DATA     ?= $(BUILD)
COST_DIR := $(DATA)/cost
DAMP_DIR := $(DATA)/damping
srtsv = $(foreach s,$(1),$(DATA)/$(s)/realizations.tsv)

# One study scene's realizations.tsv, made by a sub-make of that scene (it
# knows what is out of date; the table is rewritten only when it changes).
# The tools and the simulator stamp are made here first, so that the
# sub-makes find them made.  The sub-makes run one after another, each with
# all the job slots and its own progress count.
# When `cost` or `damping` is asked for, each study's scenes form a chain
# (`make cost damping` chains the two studies as well); other goals get no
# chain, so `make SCENE=cost_tight tables` makes that scene alone.  Only the
# top make defines these rules (a sub-make gets STUDY_SUB=1): a sub-make
# builds its own scene through scene.mk alone.
.PHONY: cost damping study-always
ifndef STUDY_SUB
STUDY_RTSV := $(filter-out $(OUT)/realizations.tsv,$(call srtsv,$(COST_SCENES) $(DAMP_SCENES)))
study-always:
$(STUDY_RTSV): $(DATA)/%/realizations.tsv: study-always | $(TOOLS) $(SIM_STAMP)
	+$(MAKE) --no-print-directory SCENE=$* BUILD=$(BUILD) DATA=$(DATA) STUDY_SUB=1 $@
chain = $(if $(word 2,$(1)),$(eval $(DATA)/$(word 2,$(1))/realizations.tsv: | $(DATA)/$(word 1,$(1))/realizations.tsv)$(call chain,$(wordlist 2,$(words $(1)),$(1))))
ifneq ($(filter cost damping,$(MAKECMDGOALS)),)
  $(call chain,$(COST_SCENES))
  $(call chain,$(DAMP_SCENES))
  ifneq ($(filter cost,$(MAKECMDGOALS)),)
    ifneq ($(filter damping,$(MAKECMDGOALS)),)
      $(call chain,$(lastword $(COST_SCENES)) $(firstword $(DAMP_SCENES)))
    endif
  endif
endif
endif

$(COST_DIR) $(DAMP_DIR):
	mkdir -p $@

$(COST_DIR)/cost.tsv: $(BIN)/jam_study_table $(call srtsv,$(COST_SCENES)) | $(COST_DIR)
	pipeline/run_step.sh $(COST_DIR)/events.jsonl study_table $@ -- \
	  $(BIN)/jam_study_table cost -b $(DATA) -o $@ $(COST_SERIES)
$(COST_DIR)/cost.pdf $(COST_DIR)/cost.png &: figures/cost.gp figures/common.gp $(COST_DIR)/cost.tsv
	pipeline/run_step.sh $(COST_DIR)/events.jsonl gnuplot $(COST_DIR)/cost.pdf -- \
	  gnuplot -c $< $(COST_DIR)/cost $(COST_DIR)/cost.tsv

$(DAMP_DIR)/damping.tsv: $(BIN)/jam_study_table $(call srtsv,$(DAMP_SCENES)) | $(DAMP_DIR)
	pipeline/run_step.sh $(DAMP_DIR)/events.jsonl study_table $@ -- \
	  $(BIN)/jam_study_table damping -b $(DATA) -o $@ $(DAMP_SCENES)
$(DAMP_DIR)/damping.pdf $(DAMP_DIR)/damping.png &: figures/damping.gp figures/common.gp $(DAMP_DIR)/damping.tsv
	pipeline/run_step.sh $(DAMP_DIR)/events.jsonl gnuplot $(DAMP_DIR)/damping.pdf -- \
	  gnuplot -c $< $(DAMP_DIR)/damping $(DAMP_DIR)/damping.tsv

cost: $(COST_DIR)/cost.tsv $(COST_DIR)/cost.pdf $(COST_DIR)/cost.png
damping: $(DAMP_DIR)/damping.tsv $(DAMP_DIR)/damping.pdf $(DAMP_DIR)/damping.png
