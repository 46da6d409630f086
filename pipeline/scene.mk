# scene.mk — the Make graph of one scene:
#   scene -> packings -> per-packing stats -> per-point stats -> scene tables
#   -> p->0 extrapolation -> mu scaling -> figures -> verify
# Every packing path names its point: $(OUT)/points/mu_<mu>/p_<p>/r<NN>.h5.
# A point's packings depend on its stamp (the physics of that point, rewritten
# only when it changes) and on the simulator stamp (a hash of the sources the
# simulator is built from), so editing one point or the analysis code reruns
# only what depends on it.  Nothing is kept past a missing input: a table
# whose packings were deleted (a failed `make point`) is remade.
#
# Progress: every step runs through pipeline/run_step.sh, which logs it and
# prints one line when it ends ("[37/228] simulate mu=0.01 p=2e-5 r01  16.6 s
# ETA 9 min"); the count is that of this make invocation, whose steps
# pipeline/plan_run.sh writes into the event log before the first one runs.
BIN        := $(BUILD)/bin
# (SCENE_FILE=path on the command line: a scene file kept elsewhere, named
# SCENE in the data folder; tests/e2e/slurm_cluster.sh uses one.)
SCENE_FILE := pipeline/scenes/$(SCENE).scene
DATA       ?= $(BUILD)
OUT        := $(DATA)/$(SCENE)
EVENTS     := $(OUT)/events.jsonl
STEP        = pipeline/run_step.sh $(EVENTS)
PROGRESS   := $(BIN)/jam_progress
# SLURM=1: each packing is one SLURM job (pipeline/slurm-submit.sh: its
# output in rNN.slurm.log, its job in the event log; docs/CLUSTER.md); the
# cheap analysis steps stay local.
LAUNCH     := $(if $(filter 1,$(SLURM)),pipeline/slurm-submit.sh,)

ifeq ($(wildcard $(SCENE_FILE)),)
  $(error SCENE=$(SCENE): no scene file $(SCENE_FILE) (scenes: $(notdir $(basename $(wildcard pipeline/scenes/*.scene)))))
endif

# The grid, generated from the scene (Make restarts after remaking it), and
# with it every point's stamp (pipeline/point_stamps.sh).  A planning dry run
# (below) takes the grid as it is: remaking it there would build tools.
# Goals that run the scene's steps need it: for them a scene that cannot
# give a grid stops make with jam_scene's message (an -include would go on
# with an empty grid and fail later, less clearly); other goals (tools,
# test, clean) do not depend on the scene being right.  A failed grid
# leaves no grid.mk.tmp behind.
GRID_GOALS := figures fig1 fig2 fig3 fig4 tables verify publish check-results point packing status
ifneq ($(filter $(GRID_GOALS) $(OUT)/%,$(MAKECMDGOALS)),)
  include $(OUT)/grid.mk
else
  -include $(OUT)/grid.mk
endif
ifndef JAM_PLANNING
$(OUT)/grid.mk: $(SCENE_FILE) $(BIN)/jam_scene
	mkdir -p $(@D)
	{ $(BIN)/jam_scene grid $< > $@.tmp && \
	  pipeline/point_stamps.sh $(BIN)/jam_scene $< $@.tmp $(OUT)/points && mv $@.tmp $@; } || \
	  { rm -f $@.tmp; exit 1; }
endif

# This make invocation, as named in the event log, and the program that
# prints the progress lines (both for pipeline/run_step.sh).
JAM_RUN      := $(shell echo "$$(date -u +%Y%m%dT%H%M%SZ)-$$PPID")-$(or $(MAKE_RESTARTS),0)
JAM_PROGRESS := $(abspath $(PROGRESS))
export JAM_RUN JAM_PROGRESS
# Its plan: the steps a dry run of the same goals lists, written into the
# event log as "planned" events, when the goals include scene steps and this
# is a real run (not -n, -q or -t: the first word of MAKEFLAGS holds the
# one-letter options, unless it is a long one).  Only once the grid is
# current: a stale grid is remade first and Make restarts, planning again.
PLANNED_GOALS := $(filter-out point packing status,$(GRID_GOALS)) $(OUT)/%
make_letters  := $(filter-out -%,$(firstword $(MAKEFLAGS)))
ifndef JAM_PLANNING
ifeq ($(findstring n,$(make_letters))$(findstring q,$(make_letters))$(findstring t,$(make_letters)),)
ifneq ($(filter $(PLANNED_GOALS),$(MAKECMDGOALS)),)
ifneq ($(shell test '$(OUT)/grid.mk' -nt '$(SCENE_FILE)' && test '$(OUT)/grid.mk' -nt '$(BIN)/jam_scene' && echo current),)
  $(shell JAM_CC='$(CC)' pipeline/plan_run.sh '$(JAM_RUN)' -- env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL \
    $(MAKE) -n --no-print-directory -C '$(CURDIR)' -f '$(firstword $(MAKEFILE_LIST))' \
    $(if $(findstring B,$(make_letters)),-B) $(MAKEOVERRIDES) JAM_PLANNING=1 $(MAKECMDGOALS))
endif
endif
endif
endif

include pipeline/sim_identity.mk
SIM_STAMP    := $(BUILD)/stamps/simulator.sha
SIM_HASH     := $(shell cat $(SIM_SRC) pipeline/build.mk | sha256sum)
$(SIM_STAMP): $(call stamp_is_stale,$(SIM_STAMP),$(SIM_HASH)) | $(BIN)/jam_simulate
	mkdir -p $(@D)
	echo '$(SIM_HASH)' > $@.tmp.$$$$ && mv $@.tmp.$$$$ $@   # (a pid-named temporary: two makes of one build tree may run at once)

# The results ledger (pipeline/ledger.mk, FORMATS.md 10): where
# $(LEDGER_DIR)/LEDGER exists, $(OUT)/ledger.mk (made by `jam_ledger list`,
# which refuses a malformed, duplicated or checksum-disagreeing record)
# names the recorded packings of each point, LEDGER_<point folder> :=
# realizations; a packing recorded there and not in the data folder has
# its statistics restored from its record (nothing simulated), and every
# packing extracted here is appended to it.  LEDGER_DIR= turns it off; a
# substitute SCENE_FILE (not pipeline/scenes/$(SCENE).scene) has it off
# unless LEDGER_DIR is given, since the committed ledger's records were made
# from the committed scene file.
LEDGER_DIR ?= $(if $(filter $(abspath pipeline/scenes/$(SCENE).scene),$(abspath $(SCENE_FILE))),results/$(SCENE)/ledger)
LEDGER_ON  := $(if $(LEDGER_DIR),$(wildcard $(LEDGER_DIR)/LEDGER))
SIM_SHORT  := $(shell printf %.16s '$(SIM_HASH)')
ifneq ($(LEDGER_ON),)
# (include, not -include: a ledger jam_ledger list refuses stops the run;
# a planning dry run takes the list as it is)
ifdef JAM_PLANNING
-include $(OUT)/ledger.mk
else
include $(OUT)/ledger.mk
endif
ifndef JAM_PLANNING
$(OUT)/ledger.mk: $(LEDGER_DIR)/LEDGER $(wildcard $(LEDGER_DIR)/r*.tsv) $(BIN)/jam_ledger
	mkdir -p $(@D)
	$(BIN)/jam_ledger list $(LEDGER_DIR) --scene $(SCENE) > $@.list
	awk '{ d = $$0; sub(/\/r[0-9]+\.h5$$/, "", d); r = substr($$0, length(d) + 3); \
	  sub(/\.h5$$/, "", r); v[d] = v[d] " " r } END { for (d in v) print "LEDGER_" d " :=" v[d] }' \
	  $@.list | LC_ALL=C sort > $@.tmp
	rm $@.list && mv $@.tmp $@
endif
endif

# REALIZATIONS=k: analyse the first k realizations of every point only (to
# see a long run's results before it has finished): the packings are the
# scene's, in their folders; the per-point
# aggregates, the scene tables, the figures and the verdicts go to
# $(ANA) = $(OUT)/first<k>/ (pipeline/results.mk publishes them as
# results/<scene>_first<k>/).
ANA := $(OUT)
ifdef REALIZATIONS
  ifneq ($(SCENE_REALIZATIONS),)
    ifeq ($(filter $(REALIZATIONS),$(shell seq 1 $(words $(SCENE_REALIZATIONS)))),)
      $(error REALIZATIONS=$(REALIZATIONS): not a number of realizations from 1 to $(words $(SCENE_REALIZATIONS)) (scene $(SCENE)))
    endif
    SCENE_REALIZATIONS := $(wordlist 1,$(REALIZATIONS),$(SCENE_REALIZATIONS))
  endif
  ANA := $(OUT)/first$(REALIZATIONS)
endif

pt  = $(OUT)/points/mu_$(1)/p_$(2)
apt = $(ANA)/points/mu_$(1)/p_$(2)
# $(call write_list,FILE,WORDS) writes WORDS into FILE (making its folder),
# for a tool that takes its paths from a list: one per packing is more than
# a command line holds.  It runs while Make expands the recipe, before any
# line of it runs, hence the folder made here.  (Here, not in build.mk, whose
# text is part of the simulator's identity.)
write_list = $(shell mkdir -p $(dir $(1)))$(file >$(1),$(2))
POINT_DIRS := $(foreach m,$(SCENE_MUS),$(foreach p,$(SCENE_PS),$(call pt,$(m),$(p))))
APOINT_DIRS := $(foreach m,$(SCENE_MUS),$(foreach p,$(SCENE_PS),$(call apt,$(m),$(p))))

# Fig. 2 is drawn at the paper's p = 2e-5 when the scene has it, else at the
# scene's lowest pressure; its scatter panels at three mu (a ledger keeps
# their samples: keep_scatter).
FIG2_P   := $(if $(filter 2e-5,$(SCENE_PS)),2e-5,$(lastword $(SCENE_PS)))
FIG2_SC_MUS := $(filter 0.001 0.316 1,$(SCENE_MUS))
FIG2_SC_MUS := $(if $(FIG2_SC_MUS),$(FIG2_SC_MUS),$(wordlist 1,3,$(SCENE_MUS)))
FIG2_SC_DIRS := $(foreach m,$(FIG2_SC_MUS),$(call pt,$(m),$(FIG2_P)))
keep_scatter = $(if $(filter $(FIG2_SC_DIRS),$(patsubst %/,%,$(dir $(1)))),--scatter)

# One point: stamp, packings, per-packing stats, per-point aggregate
# ($(1): the packings' folder, $(4): the aggregate's, the same folder unless
# REALIZATIONS is set).  The stamp is kept current by the grid.mk rule; this
# rule only replaces a deleted one.
define point_rules
$(1)/stamp.txt: | $(BIN)/jam_scene
	mkdir -p $(1)
	$(BIN)/jam_scene stamp $(SCENE_FILE) $(2) $(3) > $$@.tmp && mv $$@.tmp $$@

$(SCENE_REALIZATIONS:%=$(1)/r%.h5): $(1)/r%.h5: $(1)/stamp.txt $(SIM_STAMP) | $(PROGRESS)
	$(STEP) jam_simulate $$@ -- $(LAUNCH) $(BIN)/jam_simulate --scene $(SCENE_FILE) --mu $(2) --p $(3) \
	  --realization $$* -o $$@ --checkpoint $$@.ckpt --event-log $(EVENTS) --quiet \
	  || { rc=$$$$?; [ $$$$rc -eq 6 ] || exit $$$$rc; echo "warning: $$@ did not converge (kept, flagged)" >&2; }

# jam_extract writes rNN.stats.tsv just before rNN.stats.h5, so the .h5 is
# what tables depend on for time; the .tsv rule only reports a lost one.
# With a ledger (above): a packing it records and the data folder lacks
# has both restored from its record (jam_ledger restore: the same bytes as
# jam_extract's table, and a statistics file the aggregation reads alike);
# every packing extracted here is appended to it.
$(1)_LEDGER := $(foreach r,$(LEDGER_points/mu_$(2)/p_$(3)),$(if $(wildcard $(1)/r$(r).h5),,$(r)))
$(1)_LEDGER := $$(filter $(SCENE_REALIZATIONS),$$($(1)_LEDGER))
$(1)_LOCAL  := $$(filter-out $$($(1)_LEDGER),$(SCENE_REALIZATIONS))
$$(if $$($(1)_LOCAL),$$($(1)_LOCAL:%=$(1)/r%.stats.h5)): $(1)/r%.stats.h5: $(1)/r%.h5 $(BIN)/jam_extract \
    $(if $(LEDGER_ON),$(BIN)/jam_ledger $(BIN)/jam_packing_content) | $(PROGRESS)
	$(STEP) jam_extract $$@ -- $(BIN)/jam_extract $$< -o $(1)/r$$*.stats.h5 --tsv $(1)/r$$*.stats.tsv --realization $$*
	$(if $(LEDGER_ON),$(STEP) jam_ledger $(1)/r$$*.ledger -- $$(LEDGER_APPEND) append points/mu_$(2)/p_$(3)/r$$*.h5 $$(call keep_scatter,$$@))
$$(if $$($(1)_LEDGER),$$($(1)_LEDGER:%=$(1)/r%.stats.h5)): $(1)/r%.stats.h5: $(1)/stamp.txt $(BIN)/jam_ledger \
    | $(LEDGER_DIR)/r%.tsv $(PROGRESS)
	$(STEP) jam_ledger $$@ -- $(BIN)/jam_ledger restore $(LEDGER_DIR) --path points/mu_$(2)/p_$(3)/r$$*.h5 \
	  --stamp $$$$(sha256sum < $(1)/stamp.txt | cut -c1-16) -o $$@ --tsv $(1)/r$$*.stats.tsv
$(SCENE_REALIZATIONS:%=$(1)/r%.stats.tsv): $(1)/r%.stats.tsv: | $(1)/r%.stats.h5
	test -f $$@ || { echo "$$@ missing: remove $(1)/r$$*.stats.h5 and rerun" >&2; exit 1; }

# jam_aggregate writes cm.tsv and scatter.tsv with point.tsv, which stands
# for the three (not a grouped target: a dry run, which plans the run, would
# not see the group's dependents as out of date).
$(4)/point.tsv: $(foreach r,$(SCENE_REALIZATIONS),$(1)/r$(r).stats.h5) $(BIN)/jam_aggregate | $(PROGRESS)
	mkdir -p $(4)
	$(STEP) jam_aggregate $(4)/point.tsv -- $(BIN)/jam_aggregate -o $(4)/point.tsv --cm $(4)/cm.tsv \
	  --scatter $(4)/scatter.tsv $(foreach r,$(SCENE_REALIZATIONS),$(1)/r$(r).stats.h5)
$(4)/cm.tsv $(4)/scatter.tsv: | $(4)/point.tsv
	test -f $$@ || { echo "$$@ missing: remove $(4)/point.tsv and rerun" >&2; exit 1; }
endef
$(foreach m,$(SCENE_MUS),$(foreach p,$(SCENE_PS),$(eval $(call point_rules,$(call pt,$(m),$(p)),$(m),$(p),$(call apt,$(m),$(p))))))

# Where the packings come from, said when the scene's tables are made: the
# ledger's (their statistics restored), the data folder's, and the rest,
# simulated by this run.
N_PACKINGS    := $(words $(foreach d,$(POINT_DIRS),$(SCENE_REALIZATIONS)))
N_FROM_LEDGER := $(words $(foreach d,$(POINT_DIRS),$($(d)_LEDGER)))
ifneq ($(LEDGER_ON),)
  N_LOCAL := $(words $(foreach d,$(POINT_DIRS),$(wildcard $(SCENE_REALIZATIONS:%=$(d)/r%.h5))))
  LEDGER_NOTE := echo "ledger $(LEDGER_DIR): $(N_FROM_LEDGER) packings from the ledger, \
    $$(( $(N_PACKINGS) - $(N_FROM_LEDGER) - $(N_LOCAL) )) simulated, $(N_LOCAL) local"
endif

# Scene tables.
$(ANA)/points.tsv: $(APOINT_DIRS:%=%/point.tsv) $(BIN)/jam_tsvcat | $(PROGRESS)
	$(STEP) jam_tsvcat $@ -- $(BIN)/jam_tsvcat -o $@ $(APOINT_DIRS:%=%/point.tsv)
	$(LEDGER_NOTE)
$(ANA)/realizations.tsv: $(foreach d,$(POINT_DIRS),$(SCENE_REALIZATIONS:%=$(d)/r%.stats.h5) $(SCENE_REALIZATIONS:%=$(d)/r%.stats.tsv)) \
                         $(BIN)/jam_tsvcat | $(PROGRESS)
	$(call write_list,$@.inputs,$(foreach d,$(POINT_DIRS),$(SCENE_REALIZATIONS:%=$(d)/r%.stats.tsv)))
	$(STEP) jam_tsvcat $@ -- $(BIN)/jam_tsvcat -o $@ --inputs $@.inputs
	rm -f $@.inputs
# p -> 0 fits (src/analysis/p0fit.h).  zero.tsv: the range rule, fixed in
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
$(ANA)/zero$(1).tsv: $(ANA)/points.tsv $(ANA)/realizations.tsv $(OUT)/grid.mk $(BIN)/jam_extrapolate
	$$(STEP) jam_extrapolate $$@ -- $(BIN)/jam_extrapolate --points $(ANA)/points.tsv \
	  --realizations $(ANA)/realizations.tsv --law $(SCENE_LAW) $(ZERO_ARGS_$(1)) -o $$@
$(ANA)/muscale$(1).tsv: $(ANA)/zero$(1).tsv $(BIN)/jam_muscale
	$$(STEP) jam_muscale $$@ -- $(BIN)/jam_muscale --zero $$< -o $$@
endef
$(eval $(call zero_rules,))
$(foreach v,$(ZERO_VARIANTS),$(eval $(call zero_rules,$(v))))
ALT_TABLES := $(foreach v,$(ZERO_VARIANTS),$(ANA)/zero$(v).tsv $(ANA)/muscale$(v).tsv)

TABLES := $(ANA)/points.tsv $(ANA)/realizations.tsv $(ANA)/zero.tsv $(ANA)/muscale.tsv $(ALT_TABLES)

# Figures: each script reads only tables; their PDFs carry no date
# (pipeline/pdf_nodate.sh), so the same tables give the same bytes.
# (FIG2_P, FIG2_SC_MUS: above, with the point rules)
FIGDIR   := $(ANA)/figures
FIG_DEPS := figures/common.gp figures/distinct.gp figures/header.gp
FIG2_CM_MUS := $(filter 1 0.316 0.1 0.0316 0.01 0.00316 0.001,$(SCENE_MUS))
FIG2_CM_MUS := $(if $(FIG2_CM_MUS),$(FIG2_CM_MUS),$(SCENE_MUS))
# (point.tsv for time: cm.tsv and scatter.tsv are made with it)
FIG2_IN  := $(foreach m,$(sort $(FIG2_SC_MUS) $(FIG2_CM_MUS)),$(addprefix $(call apt,$(m),$(FIG2_P))/,scatter.tsv cm.tsv point.tsv))

$(FIGDIR):
	mkdir -p $@
$(FIGDIR)/fig1.pdf $(FIGDIR)/fig1.png &: figures/fig1.gp $(FIG_DEPS) $(ANA)/points.tsv $(ANA)/zero.tsv | $(FIGDIR) $(PROGRESS)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig1 $(ANA)/points.tsv $(ANA)/zero.tsv 3e-4
	pipeline/pdf_nodate.sh $(FIGDIR)/fig1.pdf
$(FIGDIR)/fig2.pdf $(FIGDIR)/fig2.png &: figures/fig2.gp $(FIG_DEPS) $(FIG2_IN) | $(FIGDIR) $(PROGRESS)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig2 \
	  "$(foreach m,$(FIG2_SC_MUS),$(m):$(call apt,$(m),$(FIG2_P))/scatter.tsv)" \
	  "$(foreach m,$(FIG2_CM_MUS),$(m):$(call apt,$(m),$(FIG2_P))/cm.tsv)" $(FIG2_P)
	pipeline/pdf_nodate.sh $(FIGDIR)/fig2.pdf
$(FIGDIR)/fig3.pdf $(FIGDIR)/fig3.png &: figures/fig3.gp $(FIG_DEPS) $(ANA)/points.tsv $(ANA)/zero.tsv | $(FIGDIR) $(PROGRESS)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig3 $(ANA)/points.tsv $(ANA)/zero.tsv
	pipeline/pdf_nodate.sh $(FIGDIR)/fig3.pdf
$(FIGDIR)/fig4.pdf $(FIGDIR)/fig4.png &: figures/fig4.gp $(FIG_DEPS) $(ANA)/zero.tsv $(ANA)/muscale.tsv | $(FIGDIR) $(PROGRESS)
	$(STEP) gnuplot $@ -- gnuplot -c $< $(FIGDIR)/fig4 $(ANA)/zero.tsv $(ANA)/muscale.tsv
	pipeline/pdf_nodate.sh $(FIGDIR)/fig4.pdf

FIGURES := $(foreach f,1 2 3 4,$(FIGDIR)/fig$(f).pdf $(FIGDIR)/fig$(f).png)

.PHONY: figures fig1 fig2 fig3 fig4 tables verify point packing status log plan
figures: $(FIGURES)
fig1 fig2 fig3 fig4: fig%: $(FIGDIR)/fig%.pdf
tables: $(TABLES)

# The verdict table (paper_targets/README.md), also as $(ANA)/verify.tsv;
# VERIFY_STRICT=1 fails on UNRESOLVED and NOT CHECKED too.
# (pipeline/results.mk keeps it as files for publishing.)
VERIFY_CMD = $(BIN)/jam_verify --targets paper_targets/targets.tsv --points $(ANA)/points.tsv \
	  --zero $(ANA)/zero.tsv --muscale $(ANA)/muscale.tsv \
	  $(foreach v,$(ZERO_VARIANTS),--alt $(patsubst _%,%,$(v))=$(ANA)/zero$(v).tsv,$(ANA)/muscale$(v).tsv)
verify: $(TABLES) $(BIN)/jam_verify
	$(VERIFY_CMD) --tsv $(ANA)/verify.tsv $(if $(filter 1,$(VERIFY_STRICT)),--strict)

# make point MU=.. P=..: rerun that point's packings and what depends on them.
point:
	@[ -n "$(MU)" ] && [ -n "$(P)" ] || { echo "usage: make point MU=<mu> P=<p> [SCENE=..]" >&2; exit 2; }
	@$(BIN)/jam_scene stamp $(SCENE_FILE) $(MU) $(P) > /dev/null
	echo "point mu=$(MU) p=$(P): removing its packings and statistics"
	rm -f $(addprefix $(call pt,$(MU),$(P))/,r*.h5 r*.stats.*) $(addprefix $(call apt,$(MU),$(P))/,point.tsv cm.tsv scatter.tsv)
	$(MAKE) --no-print-directory SCENE=$(SCENE) BUILD=$(BUILD) DATA=$(DATA) $(call apt,$(MU),$(P))/point.tsv figures

# make packing MU=.. P=.. R=..: a picture of one packing; MU, P and R as
# the scene's grid writes them (its packing's path), else said what they
# must be (exit 2); the picture's path printed.
PK = $(call pt,$(MU),$(P))/r$(R)
R_RANGE = $(firstword $(SCENE_REALIZATIONS))..$(lastword $(SCENE_REALIZATIONS))
packing:
	@[ -n "$(MU)" ] && [ -n "$(P)" ] && [ -n "$(R)" ] || { echo "usage: make packing MU=<mu> P=<p> R=<NN>" >&2; exit 2; }
	@$(if $(filter $(MU),$(SCENE_MUS)),,echo "make packing: MU=$(MU) is not a mu of scene $(SCENE): one of $(SCENE_MUS)" >&2; exit 2)
	@$(if $(filter $(P),$(SCENE_PS)),,echo "make packing: P=$(P) is not a p of scene $(SCENE): one of $(SCENE_PS)" >&2; exit 2)
	@$(if $(filter $(R),$(SCENE_REALIZATIONS)),,echo "make packing: R=$(R) is not a realization of scene $(SCENE): R is two digits, $(R_RANGE) ($(words $(SCENE_REALIZATIONS)) realizations)" >&2; exit 2)
	$(MAKE) --no-print-directory SCENE=$(SCENE) BUILD=$(BUILD) DATA=$(DATA) $(PK).png
	echo "packing: $(PK).png (and $(PK).pdf)"
$(OUT)/points/%.disks.tsv $(OUT)/points/%.contacts.tsv: $(OUT)/points/%.h5 $(BIN)/jam_packing_tsv
	$(BIN)/jam_packing_tsv $< --disks $(OUT)/points/$*.disks.tsv --contacts $(OUT)/points/$*.contacts.tsv
# The picture's title from its path: "mu_0.1/p_2e-5/r00" -> "μ = 0.1,
# p/(E⟨d⟩) = 2×10^{-5}, realization 00" (p in units of E⟨d⟩, MODEL.md).
pk_word  = $(word $(1),$(subst /, ,$(2)))
pk_pow10 = $(if $(word 2,$(subst e, ,$(1))),$(word 1,$(subst e, ,$(1)))×10^{$(word 2,$(subst e, ,$(1)))},$(1))
pk_title = μ = $(patsubst mu_%,%,$(call pk_word,1,$(1))),  p/(E⟨d⟩) = $(call pk_pow10,$(patsubst p_%,%,$(call pk_word,2,$(1)))),  realization $(patsubst r%,%,$(call pk_word,3,$(1)))
$(OUT)/points/%.png $(OUT)/points/%.pdf: $(OUT)/points/%.disks.tsv $(OUT)/points/%.contacts.tsv figures/packing.gp $(FIG_DEPS)
	gnuplot -c figures/packing.gp $(OUT)/points/$* $(OUT)/points/$*.disks.tsv $(OUT)/points/$*.contacts.tsv '$(call pk_title,$*)'

# make status: packings done (their file there, their last event a finish),
# running, failed; with SLURM=1 also queued, from squeue/sacct where they
# answer (pipeline/slurm-status.sh), else from the event log.
status: $(BIN)/jam_log
	@$(if $(filter 1,$(SLURM)),pipeline/slurm-status.sh $(BIN)/jam_log $(EVENTS) $(N_PACKINGS) $(N_FROM_LEDGER),\
	  $(BIN)/jam_log status --events $(EVENTS) --expect $(N_PACKINGS) --ledger $(N_FROM_LEDGER))
# make plan: the scene's CPU and wall time predicted from every event log
# under DATA (all scenes run so far), most expensive points first; where the
# scene has a results ledger, its records' events (results.mk) stand for the
# scene's own log, since they hold every packing finished here too (a fresh
# clone plans from them; the two together would count a packing twice).
PLAN_JOBS ?= $(shell nproc 2>/dev/null || echo 1)
PLAN_LOGS  = $(filter-out $(EVENTS),$(wildcard $(DATA)/*/events.jsonl)) $(ACTUAL_EVENTS)
plan: $(BIN)/jam_plan
	@mkdir -p $(OUT)
	@$(BIN)/jam_plan --scene $(SCENE_FILE) $(addprefix --events ,$(PLAN_LOGS)) \
	  -j $(PLAN_JOBS) --tsv $(OUT)/plan.tsv
log: $(BIN)/jam_log
	@$(BIN)/jam_log summary --events $(EVENTS)

# The text forms of a packing for its picture are reached only through the
# pattern rules above: keep them rather than delete them as intermediates.
# (A blanket .SECONDARY: would also let a table outlive deleted packings.)
.PRECIOUS: $(OUT)/points/%.disks.tsv $(OUT)/points/%.contacts.tsv
