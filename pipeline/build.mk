# build.mk — compile src/lib/*.c into one static library and every
# src/tools/*.c into its own program.  Adding a file needs no edit here.
ifneq ($(origin CC),environment)
  ifneq ($(origin CC),command line)
    CC := cc
  endif
endif
# The compiler, as the records of a run name it (pipeline/environment.sh).
export JAM_CC := $(CC)
PKGS    := hdf5 gsl
# -ffp-contract=off: results must not depend on FMA contraction (same bytes).
OPTFLAGS ?= -O2
CFLAGS_BASE := -std=c11 -D_GNU_SOURCE -g $(OPTFLAGS) -Wall -Wextra -Wshadow \
               -ffp-contract=off -fno-fast-math -Isrc/lib \
               $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
LDLIBS_BASE := $(shell pkg-config --libs $(PKGS) 2>/dev/null) -lm
SAN ?=
ifeq ($(SAN),1)
  OPTFLAGS := -O1
  CFLAGS_BASE += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
  LDLIBS_BASE += -fsanitize=address,undefined
  BUILD := build-san
endif

# The code version written into every output: a hash of the C sources, so it
# changes exactly when the code does.
# LIB_HDR: every library header, those of sub-folders (src/lib/contact/) too.
LIB_HDR  := $(sort $(wildcard src/lib/*.h src/lib/*/*.h))
CODE_VERSION := src-$(shell cat $(sort $(wildcard src/lib/*.[ch] src/tools/*.c) $(LIB_HDR)) | sha256sum | cut -c1-12)

LIB_SRC  := $(sort $(wildcard src/lib/*.c))
LIB_OBJ  := $(LIB_SRC:src/lib/%.c=$(BUILD)/obj/lib/%.o)
TOOL_SRC := $(sort $(wildcard src/tools/*.c))
TOOLS    := $(TOOL_SRC:src/tools/%.c=$(BUILD)/bin/%)
LIBJAM   := $(BUILD)/lib/libjam.a

.PHONY: tools
tools: $(TOOLS)

$(BUILD)/obj/lib $(BUILD)/obj/tools $(BUILD)/bin $(BUILD)/lib:
	mkdir -p $@

# version.c alone sees the version, so a version change recompiles one file.
$(BUILD)/obj/lib/version.o: CFLAGS_EXTRA = -DJAM_CODE_VERSION='"$(CODE_VERSION)"'
# Each compile and link says so in one short line (V=1: the full commands).
$(BUILD)/obj/lib/%.o: src/lib/%.c $(LIB_HDR) | $(BUILD)/obj/lib
	@echo "compile $<"
	$(CC) $(CFLAGS_BASE) $(CFLAGS_EXTRA) -MMD -c $< -o $@

$(LIBJAM): $(LIB_OBJ) | $(BUILD)/lib
	rm -f $@ && ar rcsD $@ $^

$(BUILD)/obj/tools/%.o: src/tools/%.c $(LIB_HDR) | $(BUILD)/obj/tools
	@echo "compile $<"
	$(CC) $(CFLAGS_BASE) -c $< -o $@

$(BUILD)/bin/%: $(BUILD)/obj/tools/%.o $(LIBJAM) | $(BUILD)/bin
	@echo "link $@"
	$(CC) $< $(LIBJAM) $(LDLIBS_BASE) -o $@
# A tool's object is reached only through the pattern above, which would
# make it an intermediate file that Make deletes after the link.
.SECONDARY: $(TOOL_SRC:src/tools/%.c=$(BUILD)/obj/tools/%.o)

# A stamp file records a value computed while Make reads the makefiles.
# $(call stamp_is_stale,FILE,VALUE) is FORCE when FILE does not hold VALUE
# (word for word) and empty when it does: as a prerequisite it makes the
# stamp's recipe run exactly when the value changes, so the file's time
# changes only then, and a run with nothing to do runs nothing (`make -q`
# succeeds).  A bare FORCE would run the recipe on every run.
stamp_is_stale = $(if $(filter-out $(strip $(2)),$(strip $(file <$(1))))$(filter-out $(strip $(file <$(1))),$(strip $(2))),FORCE)

# The version string is rebuilt whenever it changes.
$(BUILD)/obj/lib/version.o: $(BUILD)/code_version.txt
$(BUILD)/code_version.txt: $(call stamp_is_stale,$(BUILD)/code_version.txt,$(CODE_VERSION)) | $(BUILD)/obj/lib
	echo '$(CODE_VERSION)' > $@.tmp.$$$$ && mv $@.tmp.$$$$ $@
.PHONY: FORCE
FORCE:
