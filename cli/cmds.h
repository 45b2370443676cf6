/* cmds.h - the subcommands of the antjam harness. Each takes the words after
 * its name and returns the exit status: 0 success, 1 a run that went wrong,
 * 2 bad input (message on stderr, nothing on stdout).
 */
#ifndef CMDS_H
#define CMDS_H

int cmd_sca(int argc, char **argv);
int cmd_sweep(int argc, char **argv);
int cmd_diagram(int argc, char **argv);
int cmd_leaving(int argc, char **argv);
int cmd_merge(int argc, char **argv);
int cmd_rng(int argc, char **argv);
int cmd_langevin(int argc, char **argv);
int cmd_map(int argc, char **argv);
int cmd_fixed_points(int argc, char **argv);
int cmd_saddle_node(int argc, char **argv);
int cmd_stationary(int argc, char **argv);
int cmd_monitor(int argc, char **argv);
int cmd_console(int argc, char **argv);

#endif
