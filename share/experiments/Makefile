# The simulation figures of Nemec, Vuga and Ude, "Exploiting Previous
# Experience to Constrain Robot Sensorimotor Learning" (section V), made
# with the dmptk tools. See README.md here for what each target does.
#
#   make -C share/experiments all -j2      every figure and results/summary.md
#   make -C share/experiments fig4         one figure (its CSV tables and PNG)
#   make -C share/experiments clean        remove the results
#   make -C share/experiments dynamic -j2  the figures in the dynamic world
#   make -C share/experiments fig4-dynamic one of them
#
# Two worlds (README.md, "Two worlds"): the kinematic one (throw-sim, the
# arm executes a trajectory exactly; data/throw-db), whose tables are in
# RESULTS, and the dynamic one (throw-sim --physics mujoco, the PA-10's
# torque-limited dynamics in MuJoCo; data/throw-db-dynamic), whose tables
# of Figs. 2, 3, 4, 8 and growth are in RESULTS/dynamic (targets fig2-dynamic
# ...; `dynamic` makes them all). The cup figures (5, 6, 10) too: the 2-D
# cup-sim and data/cup-db in RESULTS, the 3-D MuJoCo cup (cup-sim --physics
# mujoco, data/cup-db-dynamic) in RESULTS/dynamic (fig5-dynamic,
# fig6-dynamic, fig10-dynamic). `all` makes both worlds and summary.md, a
# table per world.
#
# Variables (paths relative to share/experiments):
#   BIN      the directory of the dmptk tools (dmp-fit, dmp-run, dmp-db,
#            dmp-generalize, manifold-learn, power-learn, throw-sim,
#            track-ball, cup-sim); default ../../build/release/bin, which
#            `make release` at the top builds. Any Release build will do:
#            BIN=../../build/h-exp/bin
#   RESULTS  where the tables (CSV), plots (PNG) and summary.md go;
#            default results (not under version control)
#   DATA     the shipped data, only read; default ../../data
#   GNUPLOT  the gnuplot to plot with; default gnuplot. When it is missing,
#            Debian's gnuplot-nox is installed with apt-get (as root, or
#            through sudo), as the top-level Makefile's deps target does.
#   BACKEND  where the independent runs of fig2, fig4, fig8 and fig10 run
#            (../sweep.sh): local (default: in the figure's script, here),
#            parallel (GNU parallel, SHARDS shards) or slurm (a job array of
#            SHARDS tasks and a dependent gather job; make waits for it).
#            Every back end writes the same tables, byte for byte. fig3,
#            cup.sh and growth.sh have no independent runs and run here.
#   SHARDS   the number of shards for parallel and slurm; default 4
#   PARALLEL_FLAGS, SSHLOGIN   more options for GNU parallel, and its
#            --sshlogin (e.g. SSHLOGIN=:,2/ws1,2/ws2: here and two machines
#            with the same paths); SBATCH_FLAGS more options for sbatch
#            (e.g. --partition=short). Slurm needs RESULTS on a file system
#            every node sees (the shards are in RESULTS/.shards-FIG).
#
# Every experiment runs in its own scratch directory on its own copies of
# the databases, so any -j is safe; every random number is seeded, so a run
# gives the same numbers every time. `all -j2` takes 2-3 minutes on a
# 2-core machine (README.md has the time of each target).

BIN     ?= ../../build/release/bin
RESULTS ?= results
DATA    ?= ../../data
GNUPLOT ?= gnuplot
BACKEND ?= local
SHARDS  ?= 4
export SHARDS PARALLEL_FLAGS SSHLOGIN SBATCH_FLAGS
ifeq ($(filter $(BACKEND),local parallel slurm),)
$(error BACKEND=$(BACKEND): local, parallel or slurm)
endif

bin  := $(abspath $(BIN))
R    := $(abspath $(RESULTS))
data := $(abspath $(DATA))
here := $(CURDIR)

FIGS := fig2 fig3 fig4 fig5 fig6 fig8 fig10 growth
DFIGS := fig2 fig3 fig4 fig8 growth
D    := $(R)/dynamic
PNGS := $(FIGS:%=$(R)/%.png)
MDS  := $(R)/fig2.md $(R)/fig3.md $(R)/fig4.md $(R)/fig5.md $(R)/fig8.md $(R)/fig10.md $(R)/growth.md
DPNGS := $(DFIGS:%=$(D)/%.png)
DMDS := $(DFIGS:%=$(D)/%.md)
# The 3-D cup's figures in the dynamic world (Fig. 6 is made by fig5's run).
DCUPS := fig5 fig6 fig10
DPNGS += $(DCUPS:%=$(D)/%.png)
DMDS += $(D)/fig5.md $(D)/fig10.md
# Stage 1 in the paper's settings and ours (stage1.sh; a table, no plot).
MDS  += $(R)/stage1.md
DMDS += $(D)/stage1.md
tools = $(addprefix $(bin)/,$(1))
run   = mkdir -p $(R) && sh $(here)/$(1) $(bin) $(R) $(data)
# An experiment of independent runs (lib.sh's experiment): on BACKEND.
exp   = '$(here)/$(1)' '$(bin)' '$(R)' '$(data)'
sweep = $(if $(filter local,$(BACKEND)),$(call run,$(1)),mkdir -p $(R) && \
        BACKEND=$(BACKEND) sh $(here)/../sweep.sh shard $(R)/.shards-$(basename $(1)) \
        "sh $(call exp,$(1)) gather" sh $(call exp,$(1)) shard)
# The same in the dynamic world: WORLD=dynamic (lib.sh), the tables in $(D).
drun  = mkdir -p $(D) && WORLD=dynamic sh $(here)/$(1) $(bin) $(D) $(data)
dexp  = '$(here)/$(1)' '$(bin)' '$(D)' '$(data)'
dsweep = $(if $(filter local,$(BACKEND)),$(call drun,$(1)),mkdir -p $(D) && \
        BACKEND=$(BACKEND) sh $(here)/../sweep.sh shard $(D)/.shards-$(basename $(1)) \
        "WORLD=dynamic sh $(call dexp,$(1)) gather" env WORLD=dynamic sh $(call dexp,$(1)) shard)
plot  = $(GNUPLOT) -e "results='$(R)'; out='$@'; here='$(here)'" $(here)/$(1)

.PHONY: all $(FIGS) $(DFIGS:%=%-dynamic) $(DCUPS:%=%-dynamic) kinematic dynamic summary clean plot-deps cup-mujoco
.DELETE_ON_ERROR:

all: summary
summary: $(R)/summary.md
$(FIGS): %: $(R)/%.png
$(DFIGS:%=%-dynamic): %-dynamic: $(D)/%.png
$(DCUPS:%=%-dynamic): %-dynamic: $(D)/%.png
kinematic: $(PNGS) $(MDS)
dynamic: $(DPNGS) $(DMDS)

$(R)/summary.md: summary.sh $(MDS) $(PNGS) $(DMDS) $(DPNGS)
	sh $(here)/summary.sh $(R) > $@.tmp && mv $@.tmp $@

# The experiments: each script writes its tables into $(R), atomically.
$(R)/fig2.csv $(R)/fig2-runs.csv $(R)/fig2.md &: fig2.sh lib.sh $(call tools,manifold-learn throw-sim) $(data)/throw-db/index.csv
	$(call sweep,fig2.sh)
$(R)/fig3.csv $(R)/fig3.md &: fig3.sh lib.sh $(call tools,dmp-generalize dmp-run throw-sim) $(data)/throw-db/index.csv
	$(call run,fig3.sh)
$(R)/fig4.csv $(R)/fig4-runs.csv $(R)/fig4.md &: fig4.sh lib.sh $(call tools,manifold-learn power-learn dmp-run throw-sim) $(data)/throw-db/index.csv
	$(call sweep,fig4.sh)
$(R)/fig5.csv $(R)/fig6.csv $(R)/fig5.md &: cup.sh lib.sh $(call tools,manifold-learn dmp-run cup-sim) $(data)/cup-db/index.csv
	$(call run,cup.sh)
$(R)/fig8.csv $(R)/fig8-runs.csv $(R)/fig8.md &: fig8.sh lib.sh $(call tools,manifold-learn dmp-generalize dmp-run throw-sim track-ball) $(data)/throw-db/index.csv
	$(call sweep,fig8.sh)
$(R)/fig10.csv $(R)/fig10-mean.csv $(R)/fig10.md &: fig10.sh lib.sh $(call tools,manifold-learn cup-sim) $(data)/cup-db/index.csv
	$(call sweep,fig10.sh)
# The 3-D MuJoCo cup (cup-sim --physics mujoco); not part of all.
cup-mujoco: $(R)/cup-mujoco.md
$(R)/cup-mujoco-family.csv $(R)/cup-mujoco-path.csv $(R)/cup-mujoco-learn.csv $(R)/cup-mujoco.md &: cup-mujoco.sh lib.sh $(call tools,manifold-learn dmp-generalize dmp-run cup-sim) $(data)/cup-db-dynamic/index.csv
	$(call run,cup-mujoco.sh)
$(R)/growth.csv $(R)/growth-test.csv $(R)/growth.md &: growth.sh lib.sh $(call tools,dmp-db dmp-generalize dmp-run manifold-learn throw-sim) $(data)/throw-db/index.csv
	$(call run,growth.sh)

.PHONY: stage1 stage1-dynamic
stage1: $(R)/stage1.md
stage1-dynamic: $(D)/stage1.md
$(R)/stage1.csv $(R)/stage1.md &: stage1.sh lib.sh $(call tools,dmp-generalize dmp-run throw-sim) $(data)/throw-db/index.csv
	$(call run,stage1.sh)
$(D)/stage1.csv $(D)/stage1.md &: stage1.sh lib.sh $(call tools,dmp-generalize dmp-run throw-sim) $(data)/throw-db-dynamic/index.csv
	$(call drun,stage1.sh)

# The dynamic world's experiments (the same scripts, WORLD=dynamic).
$(D)/fig2.csv $(D)/fig2-runs.csv $(D)/fig2.md &: fig2.sh lib.sh $(call tools,manifold-learn throw-sim) $(data)/throw-db-dynamic/index.csv
	$(call dsweep,fig2.sh)
$(D)/fig3.csv $(D)/fig3.md &: fig3.sh lib.sh $(call tools,dmp-generalize dmp-run throw-sim) $(data)/throw-db-dynamic/index.csv
	$(call drun,fig3.sh)
$(D)/fig4.csv $(D)/fig4-runs.csv $(D)/fig4.md &: fig4.sh lib.sh $(call tools,manifold-learn power-learn dmp-run throw-sim) $(data)/throw-db-dynamic/index.csv
	$(call dsweep,fig4.sh)
$(D)/fig8.csv $(D)/fig8-runs.csv $(D)/fig8.md &: fig8.sh lib.sh $(call tools,manifold-learn dmp-generalize dmp-run throw-sim track-ball) $(data)/throw-db-dynamic/index.csv
	$(call dsweep,fig8.sh)
$(D)/growth.csv $(D)/growth-test.csv $(D)/growth.md &: growth.sh lib.sh $(call tools,dmp-db dmp-generalize dmp-run manifold-learn throw-sim) $(data)/throw-db-dynamic/index.csv
	$(call drun,growth.sh)
# The 3-D MuJoCo cup's Figs. 5, 6 and 10.
$(D)/fig5.csv $(D)/fig6.csv $(D)/fig5.md &: cup.sh lib.sh $(call tools,manifold-learn dmp-run cup-sim) $(data)/cup-db-dynamic/index.csv
	$(call drun,cup.sh)
$(D)/fig10.csv $(D)/fig10-mean.csv $(D)/fig10.md &: fig10.sh lib.sh $(call tools,manifold-learn cup-sim) $(data)/cup-db-dynamic/index.csv
	$(call dsweep,fig10.sh)
$(D)/fig6.png: fig6.gp term.gp $(D)/fig6.csv | plot-deps
	$(GNUPLOT) -e "results='$(D)'; out='$@'; here='$(here)'" $(here)/fig6.gp

# The plots (of either world: a plot reads the tables next to it).
$(D)/%.png: %.gp term.gp $(D)/%.md | plot-deps
	$(GNUPLOT) -e "results='$(D)'; out='$@'; here='$(here)'" $(here)/$*.gp
# The plots.
$(R)/fig2.png: fig2.gp term.gp $(R)/fig2.csv | plot-deps
	$(call plot,fig2.gp)
$(R)/fig3.png: fig3.gp term.gp $(R)/fig3.csv | plot-deps
	$(call plot,fig3.gp)
$(R)/fig4.png: fig4.gp term.gp $(R)/fig4.csv | plot-deps
	$(call plot,fig4.gp)
$(R)/fig5.png: fig5.gp term.gp $(R)/fig5.csv | plot-deps
	$(call plot,fig5.gp)
$(R)/fig6.png: fig6.gp term.gp $(R)/fig6.csv | plot-deps
	$(call plot,fig6.gp)
$(R)/fig8.png: fig8.gp term.gp $(R)/fig8.csv | plot-deps
	$(call plot,fig8.gp)
$(R)/fig10.png: fig10.gp term.gp $(R)/fig10.csv $(R)/fig10-mean.csv | plot-deps
	$(call plot,fig10.gp)
$(R)/growth.png: growth.gp term.gp $(R)/growth.csv $(R)/growth-test.csv | plot-deps
	$(call plot,growth.gp)

# gnuplot, installed once per make run when it is missing.
plot-deps:
	@command -v $(GNUPLOT) >/dev/null 2>&1 || { \
	  echo "experiments: $(GNUPLOT) not found; installing Debian's gnuplot-nox"; \
	  sudo=""; [ "$$(id -u)" -eq 0 ] || sudo=sudo; \
	  $$sudo apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $$sudo apt-get install -y -qq --no-install-recommends gnuplot-nox; }
	@command -v $(GNUPLOT) >/dev/null 2>&1 || { echo "experiments: still no $(GNUPLOT)" >&2; exit 1; }

# A tool that is not there: say how to get it.
$(bin)/%:
	@echo "experiments: $@ is missing: build the tools (make -C ../.. release) or give BIN=DIR" >&2; exit 1

clean:
	rm -rf $(R)
