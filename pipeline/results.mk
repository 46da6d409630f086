# results.mk — a scene's results published in the repository, and a rerun
# checked against them:
#   make publish SCENE=x        copy the scene's tables, Figs. 1-4, verdict
#                               table, run cost and a checksum list of every
#                               packing into results/x/ (RESULTS_DIR=...);
#                               with REALIZATIONS=k (pipeline/scene.mk) those
#                               of the first k realizations, results/x_first<k>/
#   make check-results SCENE=x  make the scene's packings (what is missing is
#                               simulated) and compare them with the list:
#                               names the first packing that differs, exit 1
#                               CHECK_ONLY=<regex>: only the packings whose
#                               path matches (e.g. 'mu_0.1/p_5e-6/r0[0-2]')
# A packing is checked by its content (pipeline/packing_sums.sh: the sha256
# of jam_packing_content's canonical text, which leaves out the code version
# and kernel name a file also carries) and, where the code version is the
# published one, by the bytes of its file too.
RESULTS_DIR ?= results/$(SCENE)$(if $(REALIZATIONS),_first$(REALIZATIONS))
PACKINGS    := $(foreach d,$(POINT_DIRS),$(SCENE_REALIZATIONS:%=$(d)/r%.h5))
SUMS        := $(ANA)/packings.sha256

# With a results ledger (pipeline/ledger.mk) the list and the run's cost are
# those of its records, which hold every packing finished here too: a
# publish simulates nothing the ledger has.
ifeq ($(LEDGER_ON),)
$(SUMS): $(PACKINGS) $(BIN)/jam_packing_content pipeline/packing_sums.sh
	$(call write_list,$@.list,$(PACKINGS:$(OUT)/%=%))
	pipeline/packing_sums.sh $(BIN)/jam_packing_content $(OUT) @$@.list > $@.tmp
	rm $@.list && mv $@.tmp $@
ACTUAL_EVENTS := $(EVENTS)
COST_INPUTS   := $(PACKINGS)
else
# With REALIZATIONS=k the list is that of the k realizations the tables
# hold, not of every record.
SUMS_OF_TABLES := awk -F'\t' -v keep='$(SCENE_REALIZATIONS)' \
  'BEGIN { n = split(keep, r, " "); for (i = 1; i <= n; i++) w["r" r[i] ".h5"] = 1 } \
   { m = split($$4, q, "/"); if (q[m] in w) print }'
$(SUMS): $(OUT)/ledger.mk $(BIN)/jam_ledger
	mkdir -p $(@D)
	{ echo "# packings of $(SCENE)$(if $(REALIZATIONS), (realizations $(R_RANGE))), from the ledger $(LEDGER_DIR): content sha256 (jam_packing_content), file sha256 (-: not kept there), code version, path"; \
	  printf '# content_sha256\tfile_sha256\tcode_version\tpath\n'; \
	  $(BIN)/jam_ledger sums $(LEDGER_DIR) | $(SUMS_OF_TABLES); } > $@.tmp
	mv $@.tmp $@
ACTUAL_EVENTS := $(OUT)/ledger_events.jsonl
COST_INPUTS   := $(ACTUAL_EVENTS)
$(ACTUAL_EVENTS): $(OUT)/ledger.mk $(BIN)/jam_ledger
	$(BIN)/jam_ledger events $(LEDGER_DIR) > $@.tmp && mv $@.tmp $@
# the protocol studies read each scene's cost from it (src/studies/study.h):
# a packing restored from the ledger has no event of this folder
$(ANA)/zero.tsv: | $(ACTUAL_EVENTS)
plan: $(ACTUAL_EVENTS)
endif

# The verdict table as files (the `verify` goal prints it and may fail).
$(ANA)/verify.txt: $(TABLES) $(BIN)/jam_verify paper_targets/targets.tsv
	$(VERIFY_CMD) --tsv $(ANA)/verify.tsv.part > $@.tmp || [ $$? -eq 1 ]
	mv $(ANA)/verify.tsv.part $(ANA)/verify.tsv && mv $@.tmp $@
$(ANA)/verify.tsv: | $(ANA)/verify.txt
	test -f $@ || { echo "$@ missing: remove $(ANA)/verify.txt and rerun" >&2; exit 1; }

# What the run cost, point by point, next to what `make plan` predicts for it
# from the scene's own log (its records' events with a ledger): the model
# fitted after the fact, so that the published table is the same whatever
# else DATA holds (a fresh clone has the records alone).  Before a run,
# `make plan` predicts from the other scenes' logs too (pipeline/scene.mk).
COST_PLAN_LOGS := $(ACTUAL_EVENTS)
$(ANA)/cost.tsv: $(COST_INPUTS) $(BIN)/jam_plan
	$(BIN)/jam_plan --scene $(SCENE_FILE) $(addprefix --events ,$(COST_PLAN_LOGS)) \
	  --actual $(ACTUAL_EVENTS) -j $(PLAN_JOBS) --tsv $@ > $(ANA)/cost.txt
PUBLISHED := $(TABLES) $(FIGURES) $(ANA)/verify.txt $(ANA)/verify.tsv $(ANA)/cost.tsv $(SUMS)
.PHONY: publish check-results
publish: $(PUBLISHED)
	SCENE='$(SCENE)' REALIZATIONS='$(words $(SCENE_REALIZATIONS))' PLAN_LOGS='$(COST_PLAN_LOGS:$(DATA)/%=%)' \
	  pipeline/publish_results.sh $(RESULTS_DIR) $(ANA) $(PUBLISHED:$(ANA)/%=%) cost.txt

# (with a results ledger, pipeline/ledger.mk checks against it instead)
ifeq ($(LEDGER_ON),)
ifneq ($(filter check-results,$(MAKECMDGOALS)),)
  ifeq ($(wildcard $(RESULTS_DIR)/packings.sha256),)
    $(error check-results: no $(RESULTS_DIR)/packings.sha256 (publish the scene first, or set RESULTS_DIR))
  endif
  CHECKED := $(shell grep -v '^\#' $(RESULTS_DIR)/packings.sha256 | cut -f4 | grep -E -e '$(or $(CHECK_ONLY),.)')
  ifeq ($(CHECKED),)
    $(error check-results: no packing of $(RESULTS_DIR)/packings.sha256 matches CHECK_ONLY='$(CHECK_ONLY)')
  endif
endif
check-results: $(addprefix $(OUT)/,$(CHECKED)) $(BIN)/jam_packing_content
	$(call write_list,$(OUT)/check-results.list,$(CHECKED))
	pipeline/check_results.sh $(BIN)/jam_packing_content $(RESULTS_DIR)/packings.sha256 $(OUT) @$(OUT)/check-results.list
	rm -f $(OUT)/check-results.list
endif
