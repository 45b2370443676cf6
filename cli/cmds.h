/* cmds.h - the subcommands of the antjam harness. Each takes the words after
 * its name and returns the exit status: 0 success, 1 a run that went wrong,
 * 2 bad input (message on stderr, nothing on stdout).
 */
#ifndef CMDS_H
#define CMDS_H

/* Every command, in the order antjam help lists them: X(name, function,
 * what it does), the cellular automaton's first, then the reduced model's,
 * then the boards'. main.c makes its table from CLI_COMMANDS, and each
 * function is declared from it, so a new command is one line here, in its
 * group. */
#define CLI_SCA_COMMANDS(X)                                                                    \
    X("sca", cmd_sca, "run the SCA once: stats lines and a summary, or JSON lines")            \
    X("sweep", cmd_sweep,                                                                      \
      "run the SCA or the reduced model over a grid of rho (or N) and f: CSV")                 \
    X("merge", cmd_merge, "the shards of one sweep (sweep --shard k/m) back into its CSV")     \
    X("diagram", cmd_diagram, "the space-time diagram: column states every K MCS, a matrix")  \
    X("leaving", cmd_leaving,                                                                  \
      "the PBC's leaving interval T_leaving over N and f, with a power-law fit")               \
    X("drift", cmd_drift,                                                                      \
      "the drift and noise of the PBC's size n against the reduced model's: CSV")                \
    X("lifetimes", cmd_lifetimes,                                                              \
      "the spells of free flow and of the jam over N and f: mean lifetimes, CSV")              \
    X("rng", cmd_rng, "the random stream: decimal lines, or raw words for dieharder")

#define CLI_REDUCED_COMMANDS(X)                                                                \
    X("langevin", cmd_langevin,                                                                \
      "the reduced model's Langevin equation: stats lines and n_bar, J")                       \
    X("map", cmd_map, "the reduced model's deterministic map: the trajectory of n")            \
    X("fixed-points", cmd_fixed_points,                                                        \
      "the map's fixed points and their stability over N: CSV")                                \
    X("saddle-node", cmd_saddle_node, "the saddle-node point N_c, n_c where the jam appears")  \
    X("stationary", cmd_stationary, "the Langevin equation's exact long-run n_bar and J")    \
    X("mfpt", cmd_mfpt,                                                                        \
      "the Langevin equation's exact mean times of free flow and of the jam: CSV")

#define CLI_BOARD_COMMANDS(X)                                                                  \
    X("monitor", cmd_monitor,                                                                  \
      "read a board's serial line: checked stats records, commands, CSV")                      \
    X("console", cmd_console,                                                                  \
      "the serial console of a board, on stdin/stdout or a pseudo-terminal")

#define CLI_COMMANDS(X) CLI_SCA_COMMANDS(X) CLI_REDUCED_COMMANDS(X) CLI_BOARD_COMMANDS(X)

#define CLI_COMMAND_DECL(name, fn, what) int fn(int argc, char **argv);
CLI_COMMANDS(CLI_COMMAND_DECL)
#undef CLI_COMMAND_DECL

#endif
