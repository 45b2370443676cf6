/* scaopt.h - an SCA run as the command line describes it, shared by antjam sca,
 * sweep, diagram and leaving: the common flags, the engine, the rules that tie
 * L and N together (rho to N), the --f list, each point's seed, and the start
 * of the run (burn-in, then a fresh window). Owns scaopt_t and scaopt_n_t.
 */
#ifndef SCAOPT_H
#define SCAOPT_H

#include <stdbool.h>
#include <stdint.h>
#include "cli.h"
#include "sca/engine.h"
#include "sca/sca.h"

/* The density when neither --N nor --rho is given (paper Fig. 5). */
#define SCAOPT_RHO_DEFAULT "0.075"
/* L when --L is not given and the initial condition is random. */
#define SCAOPT_L_DEFAULT 500u
/* The longest window (and burn-in): the counters are 64-bit and s_sum grows by
 * up to L * 2^16 < 2^28 per MCS, so 2^36 MCS is the hard limit; 1e10 MCS is
 * 1000 times the paper's longest run. */
#define SCAOPT_MCS_MAX 10000000000ull

typedef struct {
    sca_params_t p;  /* L and N are filled by scaopt_point */
    engine_kind_t engine; /* --engine, ENGINE_SEQUENTIAL by default (and with multispin) */
    bool multispin;  /* --engine multispin (scaopt_parse_ms with multispin_ok only) */
    uint64_t mcs;    /* the measurement window, 1 .. SCAOPT_MCS_MAX */
    uint64_t burn;   /* burn-in MCS before the window */
    bool L_given;    /* --L was on the command line */
    uint64_t L;      /* its value then */
} scaopt_t;

/* One way of giving N: directly, or as rho (in units of 1e-9) with
 * N = round(rho * 2L). text is what the user wrote, for messages. */
typedef struct {
    bool is_rho;
    uint64_t value;
    const char *text;
} scaopt_n_t;

/* The flags whose text a command with a table of its own shares (antjam
 * leaving; Q and q also the reduced model's table, cli/redopt.c): their
 * entries in the cli tables. */
#define SCAOPT_FLAG_Q {"Q", "p", "0.95", "move probability onto a cell with pheromone"}
#define SCAOPT_FLAG_q {"q", "p", "0.25", "move probability onto a cell without pheromone"}
#define SCAOPT_FLAG_BURN {"burn", "n", "0", "MCS of burn-in before the window (not measured)"}
#define SCAOPT_FLAG_F_LIST                                                               \
    {"f", "list", "0", "evaporation probabilities, comma-separated: 0,0.01,0.3,1"}

/* --L --Q --q --mcs --burn --seed --init --engine, as a cli table. */
extern const cli_flag_t scaopt_flags[];

/* --engine alone, for a command with a table of its own (antjam leaving). */
extern const cli_flag_t scaopt_engine_flags[];

/* --engine's name of the multispin engine (core/sca/multispin.h): not an
 * engine_kind_t, since it runs a word of points at once; antjam sweep alone runs it. */
#define SCAOPT_MULTISPIN "multispin"

/* Parse the flags of scaopt_flags into o (everything but L and N);
 * --engine multispin is refused (scaopt_engine's message). In this order:
 * --L, scaopt_run_flags, --engine, scaopt_window, --init. */
int scaopt_parse(const cli_args_t *a, scaopt_t *o);

/* --Q --q --mcs --burn --seed into o->p and o (o->p must be set already:
 * sca_params_default). */
int scaopt_run_flags(const cli_args_t *a, scaopt_t *o);

/* The window's rule, checked once every flag is parsed: --mcs at least 1. */
int scaopt_window(const cli_args_t *a, const scaopt_t *o);

/* scaopt_parse, but with multispin_ok --engine multispin sets o->multispin
 * (o->engine is then ENGINE_SEQUENTIAL, unused). */
int scaopt_parse_ms(const cli_args_t *a, scaopt_t *o, bool multispin_ok);

/* --engine into *kind: AJ_OK, or CLI_EXIT_USAGE with the message printed
 * (multispin too: a one-line refusal naming why, for sca, diagram, leaving). */
int scaopt_engine(const cli_args_t *a, engine_kind_t *kind);

/* N for one point at lane length L: n's value, or N = round(rho * 2L) from a
 * rho (sca_N_of_rho). L must be at most 32767, sca_N_of_rho's range: it is
 * for the SCA (ANTJAM_MAX_L) and the reduced model's sweep (REDUCED_L_MAX) alike. */
uint64_t scaopt_N(const scaopt_n_t *n, uint64_t L);

/* The seed of the point (N, f): rng_derive's 64 bits less the top one, so it
 * is below 2^63 < 1e19 and `antjam sca --seed` can read it back (the one
 * parser refuses whole parts of 20 digits). f is the prob_t, or (multispin's
 * word seed) the prob_t plus 2^32, which no point's f is. */
uint64_t scaopt_point_seed(uint64_t seed, unsigned N, uint64_t f);

/* --f as a list of at most max probabilities into f[], their number in *n;
 * an empty list is refused. */
int scaopt_f_list(const cli_args_t *a, prob_t *f, unsigned max, unsigned *n);

/* Fix L and N for one point and validate the whole parameter set, naming the
 * responsible flag on failure (--N, --rho, --L or --init). */
int scaopt_point(const cli_args_t *a, scaopt_t *o, const scaopt_n_t *n);

/* --N, --rho and --f of a one-run command, as a cli table. */
extern const cli_flag_t scaopt_point_flags[];

/* The single point of a one-run command: --f, then --N or --rho (not both;
 * rho 0.075 when neither is given), then scaopt_point. */
int scaopt_single_point(const cli_args_t *a, scaopt_t *o);

/* engine_init with o->engine, o->burn MCS of burn-in, then a fresh measurement
 * window. The state and counters are engine_sca(e). */
void scaopt_start(engine_t *e, const scaopt_t *o);

/* One point of a grid: *p is o->p with the point's f, L and N and its seed
 * derived from o->p.seed (scaopt_point_seed). */
void scaopt_point_params(const scaopt_t *o, prob_t f, uint16_t L, uint16_t N, sca_params_t *p);

/* "random" or "pbc". */
const char *scaopt_init_name(sca_init_t init);

#endif
