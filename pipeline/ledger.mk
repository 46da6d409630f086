# ledger.mk — the scene's results ledger (docs/FORMATS.md section 10,
# src/studies/ledger.h): one record per finished packing in
# $(LEDGER_DIR) = results/<scene>/ledger/, kept in the repository.
#   make ledger SCENE=x         append the records of the scene's local
#                               packings (creates the ledger; later packings
#                               are appended as they finish)
#   make check-results SCENE=x  with a ledger: re-simulate CHECK_COUNT (10)
#                               records chosen with seed CHECK_SEED (1) and
#                               the costliest, in $(OUT)/recheck/; the same
#                               content admits this code to append
# scene.mk reads the records (LEDGER_ON) and restores the statistics of
# every packing the ledger has and the data folder has not.
.PHONY: ledger
ifeq ($(LEDGER_DIR),)
  ifneq ($(filter ledger,$(MAKECMDGOALS)),)
    $(error make ledger: LEDGER_DIR is empty (the ledger is off))
  endif
endif
# jam_ledger compresses the Fig. 2a samples with zlib.
%/bin/jam_ledger %/tests/test_ledger: LDLIBS_BASE += -lz

LEDGER_APPEND = pipeline/ledger_append.sh $(BIN) $(LEDGER_DIR) $(SCENE) $(SIM_SHORT) $(OUT) $(EVENTS)
LOCAL_STATS := $(foreach d,$(POINT_DIRS),$(patsubst %.h5,%.stats.h5,$(wildcard $(SCENE_REALIZATIONS:%=$(d)/r%.h5))))
ledger: $(LOCAL_STATS) $(BIN)/jam_ledger $(BIN)/jam_packing_content
	mkdir -p $(LEDGER_DIR)   # (a new scene's results/<scene>/ does not exist yet)
	[ -f $(LEDGER_DIR)/LEDGER ] || $(BIN)/jam_ledger admit $(LEDGER_DIR) --scene $(SCENE) \
	  --simulator $(SIM_SHORT) --why "make ledger: the ledger begun"
	$(call write_list,$(OUT)/ledger.todo,$(LOCAL_STATS:$(OUT)/%.stats.h5=%.h5))
	for rel in $$(cat $(OUT)/ledger.todo); do \
	  keep=; for d in $(FIG2_SC_DIRS:$(OUT)/%=%); do [ "$${rel%/*}" != "$$d" ] || keep=--scatter; done; \
	  $(LEDGER_APPEND) append "$$rel" $$keep; \
	done
	rm -f $(OUT)/ledger.todo
	echo "ledger: the $(words $(LOCAL_STATS)) local packings are recorded in $(LEDGER_DIR)"

ifneq ($(LEDGER_ON),)
ifneq ($(filter check-results,$(MAKECMDGOALS)),)
CHECK_COUNT ?= 10
CHECK_SEED  ?= 1
RECHECK     := $(OUT)/recheck
# Not in the planning dry run (scene.mk): a recipe line naming $(MAKE) runs
# even under make -n, and with the sample already re-simulated by an
# earlier check it would admit the code, touch LEDGER, remake ledger.mk and
# restart make, which plans again: an admit per restart.  The inner make
# plans its own steps.
ifdef JAM_PLANNING
check-results: ;
else
check-results: $(BIN)/jam_ledger $(BIN)/jam_simulate $(BIN)/jam_extract $(BIN)/jam_packing_content
	pipeline/ledger_check.sh $(BIN) $(LEDGER_DIR) $(SCENE) $(SIM_SHORT) $(RECHECK) $(CHECK_COUNT) $(CHECK_SEED) \
	  $(MAKE) --no-print-directory SCENE=$(SCENE) SCENE_FILE=$(SCENE_FILE) BUILD=$(BUILD) DATA=$(RECHECK) LEDGER_DIR=
endif
endif
endif
