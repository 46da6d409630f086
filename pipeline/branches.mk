# branches.mk — `make branches SCENE=paper`: the drag-off branches of a
# scene's packings (docs/RESULTS.md, "The paper's grid").  Under the
# literal protocol (drag_off = 1) a packing made with the drag on must come
# to rest again without it; at large mu and the lowest pressures some do so
# only after a collapse and a new inflation, and end at a larger radius
# scale (rs_final) and a denser packing.  Per packing: rs_final and its
# statistics (pipeline/branch_rows.sh); per point: one or two branches by
# the rule of pipeline/branch_summary.sh, each branch's z, φ₊R, rattlers.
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
	mkdir -p $(@D)
	pipeline/branch_rows.sh $(BIN)/jam_packing_content $(OUT) $(BRANCH_PACKINGS:$(OUT)/%=%) > $@.tmp
	mv $@.tmp $@
$(BRANCH_DIR)/branches.tsv: $(BRANCH_DIR)/rows.tsv pipeline/branch_summary.sh
	pipeline/branch_summary.sh $< > $@.tmp
	mv $@.tmp $@

.PHONY: branches publish-branches
branches: $(BRANCH_DIR)/branches.tsv
publish-branches: $(BRANCH_DIR)/branches.tsv
	pipeline/publish_study.sh results/branches_$(SCENE) $(BRANCH_DIR)/rows.tsv $< -- \
	  make -j2 SCENE=$(SCENE) BUILD=$(BUILD) DATA=$(DATA) BRANCH_REALIZATIONS='$(BRANCH_REALIZATIONS)' branches
