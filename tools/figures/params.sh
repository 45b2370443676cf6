# params.sh - every seed, grid and window the figures are made from, per scale.
# Sourced by tools/figures.sh with SCALE set (quick or paper); a rerun with the
# same values gives the same CSV bytes and so the same pictures.

SEED=1
F_LIST=0,0.01,0.3,1
RHO=0.01:0.3:0.01       # Figs. 3, 4, 8, 8b: the density grid (L = 500)
L=500
GAMMA=0.245
# Fig. 6: the pbc runs (L = (N + 20) / 2); the fit uses n_bar > 20 (leaving --fit-min).
LEAVING_N=12,16,20,24,30,40,50,60,80,100,120,160,200,240
# Fig. 7: the map's fixed points, f = 0 and 0.3.
FP_N=1:400:1
FP_F="0 0.3"

# Fig. 5: f = 0, L = 500, one row every DIAG_*_EVERY MCS. Found by scanning
# `antjam sca --rho R --f 0 --every 5000 --seed S --mcs 3e6` for n jumping up
# and down. A diagram is one given trajectory, not an average: these are the
# sequential engine's (the rejection-free engine's stream is another), so
# Fig. 5 runs that engine at both scales. (a) rho = 0.075, seed 1: n is about 4.5 up to t = 1.14e6, 29 at
# 1.16e6 and 70 from 1.18e6 on (a jam forms and stays). (b) at rho = 0.075 no
# jam dissolved in 4e6 MCS of seeds 1-4, so panel b is rho = 0.07, seed 2:
# n is 4.2 at 1.365e6, 56-65 from 1.37e6, 44 at 1.385e6, 4.1 at 1.39e6.
DIAG_F=0
DIAG_A_RHO=0.075
DIAG_A_SEED=1
DIAG_A_BURN=1130000
DIAG_A_MCS=60000
DIAG_A_EVERY=50
DIAG_B_RHO=0.07
DIAG_B_SEED=2
DIAG_B_BURN=1362000
DIAG_B_MCS=36000
DIAG_B_EVERY=30
DIAG_ENGINE=sequential

# Figs. 9, 10: the spells of free flow and of the jam (antjam lifetimes, the
# LED's rule) at each point of LIFE_GROUPS, f:N list:MCS of lifetimes:MCS of
# drift, around each f's threshold (where both states last long enough to
# count and short enough to recur); antjam drift at the same points, lag
# DRIFT_TAU MCS and bins of DRIFT_BIN particles, for the calibrated reduced
# model (antjam mfpt --drift-table); and drift at DRIFT_TAU_POINT (f:N) for
# each lag of DRIFT_TAUS, DRIFT_TAU_MCS MCS each. Lifetimes counts whole
# spells from the random start (the first is left out), so no burn-in.
# ENGINE_LIFE: n(t) at every MCS needs a scalar engine; the rejection-free
# one is the faster.
ENGINE_LIFE=rejection-free
DRIFT_TAU=10
DRIFT_BIN=2
DRIFT_TAUS="1 3 30 100"

# Fig. 11: the (rho, f) plane (tools/figures/phase.sh): antjam sweep
# --jam-fraction at every density of PHASE_RHO for every f of PHASE_F (the
# paper's four among them, log-spaced below 0.1), L = 500, PHASE_BURN MCS of
# burn-in and a window of PHASE_MCS on PHASE_ENGINE, PHASE_ERRORS for error
# columns; and antjam saddle-node's N_c at each f of PHASE_F.
PHASE_RHO=0.01:0.3:0.01
PHASE_F=0,0.001,0.002,0.005,0.01,0.02,0.05,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8,0.9,1

# The fraction of time jammed across the threshold (tools/jam_fraction.sh,
# not run by tools/figures.sh; docs/results.md quotes it): antjam sweep
# --jam-fraction on the multispin engine at every density of JAM_RHO (N =
# 40 to 120 in steps of 2) for each f of JAM_F (the paper's, without f =
# 0.01, which is jammed part of the time at every density: Fig. 11), L =
# 500, JAM_BURN MCS of burn-in and a window of JAM_MCS in each of
# JAM_REPLICAS replicas (the 123 points fill two lanes of 64 slots, and
# each replica runs its own lanes, so the run costs 2 JAM_REPLICAS lanes).
JAM_RHO=0.04:0.12:0.002
JAM_F=0,0.3,1

# The calibration run before the figures (tools/figures.sh prints the wall
# time it predicts): the sweep on every CAL_RHO_EVERY-th density of the grid
# for every f, each point CAL_BURN + CAL_MCS MCS; Fig. 6 on its whole grid
# for CAL_MCS MCS; each diagram for CAL_MCS MCS; the Langevin sweep on the
# same points as the SCA's for CAL_STEPS steps. Each phase's time scales by
# its work (MCS or steps per point, points) to the real run's. Each runs
# CAL_REPEAT times and the fastest counts.
CAL_RHO_EVERY=5
CAL_REPEAT=2
CAL_BURN=2000
CAL_MCS=20000
CAL_STEPS=1000000

case $SCALE in
quick)
    # The sequential engine: these are the runs docs/results.md discusses.
    ENGINE=sequential
    SWEEP_ENGINE=sequential
    SWEEP_MCS=100000
    SWEEP_BURN=20000
    LEAVING_MCS=200000
    LANGEVIN_STEPS=1000000
    SWEEP_ERRORS=
    LEAVING_ERRORS=
    CAL_MCS=5000
    CAL_STEPS=100000
    CAL_REPEAT=1
    # Fig. 11: the sequential engine, 10^4 MCS a point.
    PHASE_ENGINE=sequential
    PHASE_MCS=10000
    PHASE_BURN=2000
    PHASE_ERRORS=
    # The jam fraction: 4 replicas of 10^5 MCS, a few free or jammed spells
    # at most near the threshold.
    JAM_MCS=100000
    JAM_BURN=20000
    JAM_REPLICAS=4
    # L = 100: the thresholds are near N = 30 (f = 0, 1) and 38 (f = 0.3),
    # and a spell lasts 10^2 to 10^5 MCS, so 10^6 MCS hold tens of them.
    LIFE_L=100
    LIFE_GROUPS="0:28,30,32,34,36:1000000:1000000 1:28,30,32,34,36:2000000:2000000
                 0.3:34,36,38,40,42:1000000:1000000"
    DRIFT_TAU_POINT=0:32
    DRIFT_TAU_MCS=1000000
    ;;
paper)
    # The paper's 10^7 MCS and 10^8 Langevin steps. Figs. 3 and 4 by the
    # multispin engine (the grid's 120 points in two lanes of 64 slots, each
    # replica a lane of its own, in words side by side on the cores: the
    # same chain in every
    # slot, J and S measured as by the others); Fig. 6 needs T_leaving, which
    # only the scalar engines measure: the rejection-free one. Error bars:
    # Figs. 3-4 from 4 independent replicas of each point (4 times the
    # work); Fig. 6 from 10 batches of 10^6 MCS of each point's one run
    # (free; a batch holds hundreds of leaving events or more, and is far
    # longer than T_leaving and the PBC's relaxation).
    ENGINE=rejection-free
    SWEEP_ERRORS="--replicas 4"
    LEAVING_ERRORS="--batches 10"
    SWEEP_ENGINE=multispin
    SWEEP_MCS=10000000
    SWEEP_BURN=100000
    LEAVING_MCS=10000000
    LANGEVIN_STEPS=100000000
    # The paper's L = 500, N = 65-85 at f = 0 and 1, 85-105 at f = 0.3:
    # mean spells of 10^5 to 10^7 MCS where both states recur (and up to
    # 10^8 at the ends), so 10^8 MCS (3 x 10^8 at f = 1, whose moves are
    # q / Q slower) hold 16 to 36 of each near the threshold; the drift
    # tables of f = 0 from 10^8 MCS too (the bins where a jam forms hold a
    # few thousand MCS of them), the others' from 10^7 (1.5 x 10^7 at f = 1).
    LIFE_L=500
    LIFE_GROUPS="0:65,70,75,80,85:100000000:100000000 1:65,70,75,80,85:300000000:15000000
                 0.3:85,90,95,100,105:100000000:10000000"
    DRIFT_TAU_POINT=0:75
    DRIFT_TAU_MCS=10000000
    # Fig. 11: 510 points in 8 lanes of 64 slots, each point 10^6 MCS after
    # 10^5 in each of 4 replicas (32 lane-runs, in words of 4 lanes).
    PHASE_ENGINE=multispin
    PHASE_MCS=1000000
    PHASE_BURN=100000
    PHASE_ERRORS="--replicas 4"
    # The jam fraction: near the threshold a spell of free flow or of the
    # jam lasts 10^5 to 10^7 MCS (lifetimes.csv), so each of 8 independent
    # replicas runs 4 x 10^6 MCS after 2 x 10^5: a few spells each, and the
    # spread of the 8 gives the error bar (16 lanes in two 512-bit words,
    # one on each core: about 12 min on 2 idle cores).
    JAM_MCS=4000000
    JAM_BURN=200000
    JAM_REPLICAS=8
    ;;
*)
    echo "params.sh: SCALE must be quick or paper (got '$SCALE')" >&2
    exit 2
    ;;
esac
