# docs.mk — the numbers of the docs come from the tables (issue 16, item 3).
#   make docs        render every table a run produced into README.md and
#                    docs/*.md, between its marker comments
#                    "<!-- make docs: pipeline/RENDERER.sh ARG... -->" and
#                    "<!-- end make docs -->" (pipeline/render_docs.sh), from
#                    the tables committed under results/<study>/ (each with a
#                    PROVENANCE: command, commit, CPU)
#   make docs-check  the same without writing: names each stale block, exit 1
#                    (tests/e2e/docs.sh runs it, so a table edited by hand or
#                    a results/ table changed without `make docs` fails)
#   make publish-studies  the tables of `make cost damping` (under $(DATA))
#                    into results/cost/ and results/damping/
#   (make publish-protocol, publish-budget: pipeline/protocol.mk, budget.mk)
# Renderers: pipeline/study_docs.sh (cost, damping), pipeline/verify_table.sh
# (the verdict tables), pipeline/first_hour_docs.sh (the README's first run:
# results/default/cost.tsv, which `make publish` writes, and
# results/install/first_hour.tsv, which `pipeline/first_hour.sh BUILD
# DATA/default > results/install/first_hour.tsv` measures after a run),
# pipeline/scene_cost_docs.sh (what published runs cost: their cost.tsv).
# results/paper/ is published by pipeline/results.mk.
DOCS_MD := README.md $(sort $(wildcard docs/*.md))
.PHONY: docs docs-check publish-studies
docs:
	pipeline/render_docs.sh $(DOCS_MD)
docs-check:
	pipeline/render_docs.sh --check $(DOCS_MD)

STUDY_PUBLISH_CMD = make -j2 BUILD=$(BUILD) DATA=$(DATA) cost damping
publish-studies: $(COST_DIR)/cost.tsv $(DAMP_DIR)/damping.tsv
	pipeline/publish_study.sh results/cost $(COST_DIR)/cost.tsv $(STUDY_PUBLISH_CMD)
	pipeline/publish_study.sh results/damping $(DAMP_DIR)/damping.tsv $(STUDY_PUBLISH_CMD)

