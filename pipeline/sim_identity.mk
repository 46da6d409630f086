# sim_identity.mk — the simulator's identity, SIM_HASH: a hash of the sources
# of the layers the simulator may see (LAYER_SEES_sim in pipeline/build.mk:
# base, model, sim), of its program and of the build's flags.  Every packing's
# point depends on it through SIM_STAMP (pipeline/scene.mk), so a change here
# simulates the packings again; the analysis and study layers are not part of
# it, so an edit or a new file there never does (tests/e2e/sim_identity.sh).
# Needs pipeline/build.mk read first.
SIM_SRC  := $(sort $(foreach l,$(LAYER_SEES_sim),$(wildcard src/$(l)/*.[ch] src/$(l)/*/*.h))) src/tools/jam_simulate.c
SIM_HASH := $(shell cat $(SIM_SRC) pipeline/build.mk | sha256sum)

.PHONY: sim-hash
sim-hash:
	@echo '$(SIM_HASH)'
