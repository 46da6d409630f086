# hardening.mk — the suite under sanitizers, the tools under valgrind, and
# libFuzzer on the two parsers of untrusted files.
#   make san-test        `make SAN=1 test`: every unit and e2e test built with
#                        ASan + UBSan (no recovery) into build-san/
#   make valgrind-test   memcheck with full leak checking on the tiny scene:
#                        a run to convergence, a run interrupted by SIGINT and
#                        resumed from its checkpoint, a --from run, jam_extract,
#                        three error paths, and the analysis chain (aggregate,
#                        tsvcat, extrapolate, muscale, verify, plan)
#   make fuzz            tests/fuzz/fuzz_*.c built with clang (libFuzzer, ASan,
#                        UBSan) into build-fuzz/, each run FUZZ_SECONDS (30);
#                        the corpus grows in build-fuzz/corpus_*/ (seeded from
#                        tests/fuzz/corpus_*/) and is kept between runs;
#                        crashing inputs land in build-fuzz/crashes/; leaks
#                        inside libhdf5 itself are suppressed (tests/fuzz/lsan.supp)
# Needs: valgrind; clang with its runtime (Debian: clang, libclang-rt-dev).
.PHONY: san-test valgrind-test fuzz fuzz-build fuzz-lib

san-test:
	$(MAKE) --no-print-directory SAN=1 test

# ---- valgrind --------------------------------------------------------------
VALGRIND ?= valgrind
VG_FLAGS := --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible \
            --track-origins=yes --quiet
VG_DIR := $(BUILD)/valgrind
VG_SCENE := pipeline/scenes/tiny.scene

# vg_expect CODE CMD...: CMD under valgrind must exit CODE (valgrind's own
# errors exit 97, so a tool's error code cannot hide them)
vg_expect = rc=0; $(VALGRIND) $(VG_FLAGS) --error-exitcode=97 $(2) || rc=$$?; \
	if [ $$rc -ne $(1) ]; then echo "valgrind-test: FAIL (exit $$rc, want $(1)): $(2)"; exit 1; fi

valgrind-test: $(TOOLS)
	@command -v $(VALGRIND) > /dev/null || { echo "valgrind-test: valgrind is not installed"; exit 1; }
	rm -rf $(VG_DIR) && mkdir -p $(VG_DIR)
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_simulate --scene $(VG_SCENE) --mu 0.01 --p 1e-3 \
	    --realization 0 -o $(VG_DIR)/r0.h5 --event-log $(VG_DIR)/events.jsonl --quiet
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_extract $(VG_DIR)/r0.h5 -o $(VG_DIR)/r0.stats.h5 \
	    --tsv $(VG_DIR)/r0.stats.tsv
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_simulate --scene $(VG_SCENE) --from $(VG_DIR)/r0.h5 \
	    --mu 0.01 --steps 3000 -o $(VG_DIR)/from.h5 --quiet
	printf 'n = 200\nhold_steps = 5000\ntol_force = 1e-6\nmax_steps = 20000\ncheckpoint_every = 2000\n' \
	    > $(VG_DIR)/ck.scene
	@# SIGINT after 4 s (about step 10^4 under valgrind): checkpoint, exit 7; then resume to the cap (exit 6)
	rc=0; timeout --preserve-status -s INT 4 $(VALGRIND) $(VG_FLAGS) --error-exitcode=97 $(BUILD)/bin/jam_simulate \
	    --scene $(VG_DIR)/ck.scene --mu 0.5 --p 1e-4 -o $(VG_DIR)/ck.h5 --checkpoint $(VG_DIR)/ck.ckpt \
	    --quiet || rc=$$?; \
	  if [ $$rc -ne 7 ] && [ $$rc -ne 6 ]; then echo "valgrind-test: FAIL: interrupted run exit $$rc"; exit 1; fi
	@$(call vg_expect,6,$(BUILD)/bin/jam_simulate --scene $(VG_DIR)/ck.scene --mu 0.5 --p 1e-4 \
	    -o $(VG_DIR)/ck.h5 --checkpoint $(VG_DIR)/ck.ckpt --quiet)
	@echo "valgrind-test: three error paths (each prints its error):"
	printf 'n = 64\nhold_stepz = 10\n' > $(VG_DIR)/bad.scene
	@$(call vg_expect,3,$(BUILD)/bin/jam_simulate --scene $(VG_DIR)/bad.scene --mu 0.1 --p 1e-3 \
	    -o $(VG_DIR)/bad.h5 --quiet)
	head -c 5000 $(VG_DIR)/r0.h5 > $(VG_DIR)/cut.h5
	@$(call vg_expect,3,$(BUILD)/bin/jam_extract $(VG_DIR)/cut.h5 -o $(VG_DIR)/cut.stats.h5)
	@$(call vg_expect,3,$(BUILD)/bin/jam_simulate --scene $(VG_SCENE) --from $(VG_DIR)/cut.h5 \
	    --evaluate -o $(VG_DIR)/cut2.h5 --quiet)
	@echo "valgrind-test: the analysis chain on that packing and on synthetic tables:"
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_aggregate -o $(VG_DIR)/point.tsv --cm $(VG_DIR)/cm.tsv \
	    --scatter $(VG_DIR)/scatter.tsv $(VG_DIR)/r0.stats.h5
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_tsvcat -o $(VG_DIR)/points.tsv $(VG_DIR)/point.tsv
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_tsvcat -o $(VG_DIR)/realizations.tsv $(VG_DIR)/r0.stats.tsv
	@# one pressure: every p -> 0 series is 'no data', a path of its own
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_extrapolate --points $(VG_DIR)/points.tsv \
	    --realizations $(VG_DIR)/realizations.tsv --boot 20 -o $(VG_DIR)/zero1.tsv
	bash -c '. tests/e2e/lib/synth.sh && synth $(VG_DIR)/syn'
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_muscale --zero $(VG_DIR)/syn/zero.tsv -o $(VG_DIR)/syn/mu.tsv
	$(VALGRIND) $(VG_FLAGS) $(BUILD)/bin/jam_verify --targets paper_targets/targets.tsv \
	    --points $(VG_DIR)/syn/points.tsv --zero $(VG_DIR)/syn/zero.tsv --muscale $(VG_DIR)/syn/muscale.tsv \
	    --alt refit=$(VG_DIR)/syn/zero.tsv,$(VG_DIR)/syn/mu.tsv --tsv $(VG_DIR)/syn/verify.tsv > /dev/null
	@# two packings are too few for the steps model: exit 3, through the error path
	@$(call vg_expect,3,$(BUILD)/bin/jam_plan --scene $(VG_SCENE) --events $(VG_DIR)/events.jsonl \
	    --events $(VG_DIR)/syn/none.jsonl)
	@echo "valgrind-test: clean (no memory errors, no leaks) in 16 runs"

# ---- libFuzzer ---------------------------------------------------------------
FUZZ_SECONDS ?= 30
FUZZ_CC ?= clang
FUZZ_DIR := build-fuzz
FUZZ_SAN := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
# the harnesses rewrite one input file per run: on tmpfs, not on a disk
FUZZ_TMP ?= $(shell [ -d /dev/shm ] && [ -w /dev/shm ] && echo /dev/shm || echo $(FUZZ_DIR)/tmp)
FUZZ_SRC := $(sort $(wildcard tests/fuzz/fuzz_*.c))
FUZZ_BINS := $(FUZZ_SRC:tests/fuzz/%.c=$(FUZZ_DIR)/%)

# The library, instrumented for coverage and sanitizers (its own build tree).
fuzz-lib:
	@echo 'int LLVMFuzzerTestOneInput(const char *d, long n) { return 0; }' | \
	  $(FUZZ_CC) -fsanitize=fuzzer -x c - -o /dev/null || \
	  { echo "fuzz: $(FUZZ_CC) -fsanitize=fuzzer does not link (Debian: apt-get install clang libclang-rt-dev)"; exit 1; }
	$(MAKE) --no-print-directory -f pipeline/build.mk BUILD=$(FUZZ_DIR) SAN= CC=$(FUZZ_CC) \
	    OPTFLAGS="-O1 $(FUZZ_SAN) -fsanitize=fuzzer-no-link" $(FUZZ_DIR)/lib/libjam.a

$(FUZZ_BINS): $(FUZZ_DIR)/%: tests/fuzz/%.c fuzz-lib
	$(FUZZ_CC) -std=c11 -D_GNU_SOURCE -g -O1 $(FUZZ_SAN) -fsanitize=fuzzer $(ALL_INCLUDES) \
	    $(shell pkg-config --cflags $(PKGS) 2>/dev/null) $< $(FUZZ_DIR)/lib/libjam.a \
	    $(shell pkg-config --libs $(PKGS) 2>/dev/null) -lm -o $@

fuzz-build: $(FUZZ_BINS)

fuzz: $(FUZZ_BINS)
	mkdir -p $(FUZZ_DIR)/crashes $(FUZZ_DIR)/tmp
	for h in $(notdir $(FUZZ_BINS)); do \
	  c=$${h#fuzz_}; mkdir -p $(FUZZ_DIR)/corpus_$$c; \
	  echo "== $$h: $(FUZZ_SECONDS) s, corpus $(FUZZ_DIR)/corpus_$$c + tests/fuzz/corpus_$$c"; \
	  rc=0; TMPDIR=$(FUZZ_TMP) LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp \
	    $(FUZZ_DIR)/$$h -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 \
	      -max_len=65536 -timeout=20 -rss_limit_mb=2048 -artifact_prefix=$(FUZZ_DIR)/crashes/$$h- \
	      $(FUZZ_DIR)/corpus_$$c tests/fuzz/corpus_$$c 2> $(FUZZ_DIR)/$$h.log || rc=$$?; \
	  grep -E '^(stat::number_of_executed_units|stat::new_units_added|Done)|ERROR|SUMMARY' \
	      $(FUZZ_DIR)/$$h.log || true; \
	  echo "   corpus: $$(ls $(FUZZ_DIR)/corpus_$$c | wc -l) files; log $(FUZZ_DIR)/$$h.log"; \
	  if [ $$rc -ne 0 ]; then echo "fuzz: $$h found a crash (exit $$rc): $(FUZZ_DIR)/crashes/"; exit 1; fi; \
	done
