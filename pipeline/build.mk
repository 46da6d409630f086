# build.mk — compile the library's layers (src/<layer>/*.c) into one static
# library and every src/tools/*.c into its own program.  Adding a file needs
# no edit here; adding a layer is one line of LAYER_SEES.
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
               -ffp-contract=off -fno-fast-math \
               $(shell pkg-config --cflags $(PKGS) 2>/dev/null)
LDLIBS_BASE := $(shell pkg-config --libs $(PKGS) 2>/dev/null) -lm
SAN ?=
ifeq ($(SAN),1)
  OPTFLAGS := -O1
  CFLAGS_BASE += -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
  LDLIBS_BASE += -fsanitize=address,undefined
  BUILD := build-san
endif

# The layers, lowest first (docs/MODEL.md, "Where things live"):
#   base      status, numbers, atomic files, HDF5/TSV/JSONL helpers, version
#   model     the scene and the packing file
#   sim       the simulator (contact/: its force-law pieces)
#   analysis  contact statistics, fits, extrapolation, the verdicts
#   studies   plans, costs, ledgers, the protocol and budget studies
# A layer's files compile with the include paths of the layers it may see
# (LAYER_SEES) and no others, so "the simulator never sees the analysis" is
# the compiler's to enforce.  Tools and tests see every layer.
LAYERS := base model sim analysis studies
LAYER_SEES_base     := base
LAYER_SEES_model    := base model
LAYER_SEES_sim      := base model sim
LAYER_SEES_analysis := base model analysis
LAYER_SEES_studies  := base model analysis studies
layer_includes = $(addprefix -Isrc/,$(LAYER_SEES_$(1)))
layer_headers  = $(sort $(foreach l,$(LAYER_SEES_$(1)),$(wildcard src/$(l)/*.h src/$(l)/*/*.h)))
ALL_INCLUDES := $(addprefix -Isrc/,$(LAYERS))

# The code version written into every output: a hash of the C sources, so it
# changes exactly when the code does.
# LIB_HDR: every library header, those of sub-folders (src/sim/contact/) too.
LIB_HDR  := $(sort $(foreach l,$(LAYERS),$(wildcard src/$(l)/*.h src/$(l)/*/*.h)))
LIB_SRC  := $(sort $(foreach l,$(LAYERS),$(wildcard src/$(l)/*.c)))
CODE_VERSION := src-$(shell cat $(sort $(LIB_SRC) $(wildcard src/tools/*.c) $(LIB_HDR)) | sha256sum | cut -c1-12)

LIB_OBJ  := $(LIB_SRC:src/%.c=$(BUILD)/obj/%.o)
TOOL_SRC := $(sort $(wildcard src/tools/*.c))
TOOLS    := $(TOOL_SRC:src/tools/%.c=$(BUILD)/bin/%)
LIBJAM   := $(BUILD)/lib/libjam.a

.PHONY: tools
tools: $(TOOLS)

$(addprefix $(BUILD)/obj/,$(LAYERS) tools) $(BUILD)/bin $(BUILD)/lib:
	mkdir -p $@

# version.c alone sees the version, so a version change recompiles one file.
$(BUILD)/obj/base/version.o: CFLAGS_EXTRA = -DJAM_CODE_VERSION='"$(CODE_VERSION)"'
# Each compile and link says so in one short line (V=1: the full commands).
define layer_rule
$$(BUILD)/obj/$(1)/%.o: src/$(1)/%.c $$(call layer_headers,$(1)) | $$(BUILD)/obj/$(1)
	@echo "compile $$<"
	$$(CC) $$(CFLAGS_BASE) $$(call layer_includes,$(1)) $$(CFLAGS_EXTRA) -MMD -c $$< -o $$@
endef
$(foreach l,$(LAYERS),$(eval $(call layer_rule,$(l))))

$(LIBJAM): $(LIB_OBJ) | $(BUILD)/lib
	rm -f $@ && ar rcsD $@ $^

$(BUILD)/obj/tools/%.o: src/tools/%.c $(LIB_HDR) | $(BUILD)/obj/tools
	@echo "compile $<"
	$(CC) $(CFLAGS_BASE) $(ALL_INCLUDES) -c $< -o $@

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
$(BUILD)/obj/base/version.o: $(BUILD)/code_version.txt
$(BUILD)/code_version.txt: $(call stamp_is_stale,$(BUILD)/code_version.txt,$(CODE_VERSION)) | $(BUILD)/obj/base
	echo '$(CODE_VERSION)' > $@.tmp.$$$$ && mv $@.tmp.$$$$ $@
.PHONY: FORCE
FORCE:
