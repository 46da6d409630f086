# budget.mk — `make budget`: the error budget of the headline numbers
# (src/tools/jam_budget.c, src/studies/budget.h): per headline of a published
# verify table its statistical error and the realizations it needs, the fit
# range's shift, and each protocol knob's shift and CPU, measured on the
# study scenes of `make cost` (time step, stopping rule) and `make protocol`
# (N); and the accuracy-cost figure (figures/budget.gp).
# -> $(DATA)/budget/budget.tsv, curves.tsv, budget.pdf, budget.png
#
# It reads the study scenes' data and runs no simulation: run
# `make cost protocol` first (a missing input fails with that message).
# BUDGET_RESULTS: the published result whose verify.tsv and cost.tsv
# (jam_plan --actual) are budgeted.

BUDGET_RESULTS ?= results/paper_first3
BUDGET_DIR     := $(DATA)/budget
# KNOB:SETTING:DIR:REF_DIR[:unpaired]; SETTING default: the paper grid's own
# setting, against the more expensive reference; N = 2000 with
# PROTOCOL_N2000=1 (as make protocol)
BUDGET_KNOBS   := dt:default:$(DATA)/cost_default:$(DATA)/cost_dt01 \
                  dt:0.04:$(DATA)/cost_dt04:$(DATA)/cost_dt01 \
                  stopping:default:$(DATA)/cost_default:$(DATA)/cost_tight \
                  stopping:loose:$(DATA)/cost_loose:$(DATA)/cost_tight \
                  N:500:$(DATA)/protocol_n500:$(DATA)/protocol_n1000:unpaired \
                  N:250:$(DATA)/protocol_n250:$(DATA)/protocol_n1000:unpaired \
                  $(if $(filter 1,$(PROTOCOL_N2000)),N:2000:$(DATA)/protocol_n2000:$(DATA)/protocol_n1000:unpaired)
budget_dirs    = $(sort $(foreach k,$(1),$(word 3,$(subst :, ,$(k))) $(word 4,$(subst :, ,$(k)))))
BUDGET_INPUTS  := $(foreach d,$(call budget_dirs,$(BUDGET_KNOBS)),$(d)/realizations.tsv $(d)/events.jsonl)

# The scenes' files are not prerequisites (their rules in cost.mk and
# protocol.mk would run the simulations): a stamp holds their checksum,
# computed only when a budget target is asked for, and changes when they do.
ifneq ($(filter budget $(BUDGET_DIR)/%,$(MAKECMDGOALS)),)
  BUDGET_SIG := $(shell cat $(wildcard $(BUDGET_INPUTS)) /dev/null | sha256sum | cut -c1-16) \
                $(words $(wildcard $(BUDGET_INPUTS)))
endif
$(BUDGET_DIR):
	mkdir -p $@
$(BUDGET_DIR)/inputs.sha: $(call stamp_is_stale,$(BUDGET_DIR)/inputs.sha,$(BUDGET_SIG)) | $(BUDGET_DIR)
	echo '$(BUDGET_SIG)' > $@.tmp && mv $@.tmp $@

$(BUDGET_DIR)/budget.tsv $(BUDGET_DIR)/curves.tsv &: $(BUDGET_DIR)/inputs.sha $(BIN)/jam_budget \
    $(BUDGET_RESULTS)/verify.tsv $(BUDGET_RESULTS)/cost.tsv
	for f in $(BUDGET_INPUTS); do test -s "$$f" || { \
	  echo "budget: $$f missing: run make cost protocol first (DATA=$(DATA))" >&2; exit 1; }; done
	pipeline/run_step.sh $(BUDGET_DIR)/events.jsonl budget $(BUDGET_DIR)/budget.tsv -- \
	  $(BIN)/jam_budget -o $(BUDGET_DIR)/budget.tsv --curves $(BUDGET_DIR)/curves.tsv \
	  --verify $(BUDGET_RESULTS)/verify.tsv --scene-cost $(BUDGET_RESULTS)/cost.tsv $(BUDGET_KNOBS)
$(BUDGET_DIR)/budget.pdf $(BUDGET_DIR)/budget.png &: figures/budget.gp figures/common.gp $(BUDGET_DIR)/curves.tsv
	pipeline/run_step.sh $(BUDGET_DIR)/events.jsonl gnuplot $(BUDGET_DIR)/budget.pdf -- \
	  gnuplot -c $< $(BUDGET_DIR)/budget $(BUDGET_DIR)/curves.tsv

.PHONY: budget
budget: $(addprefix $(BUDGET_DIR)/,budget.tsv curves.tsv budget.pdf budget.png)

# The budget's tables and figure into results/budget/ (the input of make docs)
.PHONY: publish-budget
publish-budget: $(addprefix $(BUDGET_DIR)/,budget.tsv curves.tsv budget.pdf budget.png)
	pipeline/publish_study.sh results/budget $^ -- make BUILD=$(BUILD) DATA=$(DATA) BUDGET_RESULTS=$(BUDGET_RESULTS) budget
