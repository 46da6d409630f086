# tests.mk — every tests/unit/test_*.c is one cmocka program linked with the
# library; every tests/e2e/*.sh is an end-to-end script.  `make test` runs all.
TEST_SRC  := $(sort $(wildcard tests/unit/test_*.c))
TEST_BINS := $(TEST_SRC:tests/unit/%.c=$(BUILD)/tests/%)
E2E       := $(sort $(wildcard tests/e2e/*.sh))

$(BUILD)/tests:
	mkdir -p $@
# The bench states are found relative to the repository root, where the
# tests run (run_tests.sh is started from here).
$(BUILD)/tests/%: tests/unit/%.c $(LIBJAM) $(LIB_HDR) $(wildcard tests/unit/*.h) | $(BUILD)/tests
	$(CC) $(CFLAGS_BASE) $(ALL_INCLUDES) -Itests/unit -DJAM_BENCH_STATES='"tests/bench/states"' $< $(LIBJAM) \
	  $(LDLIBS_BASE) -lcmocka -o $@

.PHONY: test unit-test e2e-test
unit-test: $(TEST_BINS) $(TOOLS)
	@BUILD=$(BUILD) pipeline/run_tests.sh $(TEST_BINS)
e2e-test: $(TEST_BINS) $(TOOLS)   # scratch_tmpdir.sh runs a few unit programs
	@BUILD=$(BUILD) pipeline/run_tests.sh -- $(E2E)
test: $(TEST_BINS) $(TOOLS)
	@BUILD=$(BUILD) pipeline/run_tests.sh $(TEST_BINS) -- $(E2E)

# test_quantity_added is linked with the table of per-packing quantities
# built with one row more (tests/unit/quantities_extra.inc), ahead of the
# library's own (whose object is then not taken from the archive).
$(BUILD)/tests/quantities_extra.o: src/analysis/quantities.c tests/unit/quantities_extra.inc $(LIB_HDR) | $(BUILD)/tests
	$(CC) $(CFLAGS_BASE) $(call layer_includes,analysis) -Itests/unit \
	  -DJAM_QUANTITIES_TEST_ROWS='"quantities_extra.inc"' -c $< -o $@
$(BUILD)/tests/test_quantity_added: tests/unit/test_quantity_added.c $(BUILD)/tests/quantities_extra.o \
                                    $(LIBJAM) $(LIB_HDR) $(wildcard tests/unit/*.h) | $(BUILD)/tests
	$(CC) $(CFLAGS_BASE) $(ALL_INCLUDES) -Itests/unit $< $(BUILD)/tests/quantities_extra.o $(LIBJAM) \
	  $(LDLIBS_BASE) -lcmocka -o $@
