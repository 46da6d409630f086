# branches.mk — `make branches SCENE=paper`: the drag-off branches of a
# scene's packings (docs/RESULTS.md, "The paper's grid").  Under the
# literal protocol (drag_off = 1) a packing made with the drag on must come
# to rest again without it; at large mu and the lowest pressures some do so
# only after their contact network gives way and the controller inflates
# the grains further, and they end at a larger radius scale (rs_final) and
# denser.  Per packing (pipeline/branch_rows.sh): rs_final, its statistics,
# and from the data folder's event log how far the contact number fell once
# the drag was off (the log is no prerequisite: its lines for a packing
# change only when the packing is made again).  Per point
# (pipeline/branch_summary.sh): one or two branches by a stated rule, each
# branch's z, φ₊R, rattlers and that fall.
#   -> $(ANA)/branches/rows.tsv, $(ANA)/branches/branches.tsv
# BRANCH_REALIZATIONS (default: the scene's): which realizations; their
# packings must be in the data folder (those a ledger restored are
# simulated again: the ledger keeps statistics, not the radius scale).
# `make publish-branches` puts both tables into results/branches_<scene>/.

BRANCH_REALIZATIONS ?= $(SCENE_REALIZATIONS)
BRANCH_DIR          := $(ANA)/branches
BRANCH_PACKINGS     := $(foreach d,$(POINT_DIRS),$(BRANCH_REALIZATIONS:%=$(d)/r%.h5))

$(BRANCH_DIR)/rows.tsv: $(BRANCH_PACKINGS) $(BRANCH_PACKINGS:.h5=.stats.h5) $(BIN)/jam_packing_content \
    pipeline/branch_rows.sh
	$(call write_list,$@.list,$(BRANCH_PACKINGS:$(OUT)/%=%))
	pipeline/branch_rows.sh $(BIN)/jam_packing_content $(OUT) $(if $(wildcard $(EVENTS)),$(EVENTS),-) @$@.list > $@.tmp
	rm $@.list && mv $@.tmp $@
$(BRANCH_DIR)/branches.tsv: $(BRANCH_DIR)/rows.tsv pipeline/branch_summary.sh
	pipeline/branch_summary.sh $< > $@.tmp
	mv $@.tmp $@

.PHONY: branches publish-branches
branches: $(BRANCH_DIR)/branches.tsv
publish-branches: $(BRANCH_DIR)/branches.tsv
	pipeline/publish_study.sh results/branches_$(SCENE) $(BRANCH_DIR)/rows.tsv $< -- \
	  make -j2 SCENE=$(SCENE) BUILD=$(BUILD) DATA=$(DATA) BRANCH_REALIZATIONS='$(BRANCH_REALIZATIONS)' branches
