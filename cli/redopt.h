/* redopt.h - the reduced model as the command line describes it, shared by
 * antjam langevin, map, fixed-points, saddle-node, stationary and the reduced
 * sweeps: the common flags and their checks (L, N, Gamma, dt, steps), with
 * messages that name the flag. Owns redopt_t.
 */
#ifndef REDOPT_H
#define REDOPT_H

#include <stdbool.h>
#include <stdint.h>
#include "cli.h"
#include "reduced/fx.h"
#include "text/fmt.h"
#include "reduced/langevin.h"
#include "reduced/reduced.h"

/* The longest Langevin run: the 128-bit sum holds any, but 1e12 steps is 10^4
 * times the paper's 10^8. */
#define REDOPT_STEPS_MAX 1000000000000ull

typedef struct {
    reduced_params_t p;     /* L, Q, q, f; N when the command has one */
    uint64_t N_e9;      /* N as given, in units of 1e-9 (PARSE_E9) */
    uint64_t gamma_e9;  /* Gamma as given (0 when the command has none) */
    fx_t gamma;
} redopt_t;

/* --L as a row of a cli table (REDUCED_L_MAX as the help prints it). */
#define REDOPT_L_MAX_TEXT "32767"
#define REDOPT_FLAG_L {"L", "n", "500", "lane length, 1 .. " REDOPT_L_MAX_TEXT}

/* --L --f --Q --q, as a cli table. */
extern const cli_flag_t redopt_model_flags[];
/* --N (one value). */
extern const cli_flag_t redopt_n_flag[];
/* --Gamma. */
extern const cli_flag_t redopt_gamma_flag[];
/* --Gamma, --dt and --steps as antjam sweep has them, for --model langevin
 * and stationary (their help says which model reads each). */
extern const cli_flag_t redopt_sweep_flags[];

/* Parse --L --f --Q --q into o->p (N left at 1) and, when the command has it,
 * --Gamma into o->gamma (redopt_gamma). */
int redopt_parse(const cli_args_t *a, redopt_t *o);

/* redopt_parse without --f (o->p.f left at 0): for a command whose --f is a
 * list. */
int redopt_parse_no_f(const cli_args_t *a, redopt_t *o);

/* --Gamma in units of 1e-9 into *e9: 0.001 .. 1000. */
int redopt_gamma(const cli_args_t *a, uint64_t *e9);

/* --dt (in units of 1e-9, above 0 and at most 100) and --steps (1 ..
 * REDOPT_STEPS_MAX) of a Langevin run; both parsed before either is checked. */
int redopt_run(const cli_args_t *a, uint64_t *dt_e9, uint64_t *steps);

/* Parse an N (text, in units of 1e-9 into *e9) for flag `name`; a cli_value_fn. */
int redopt_n(const cli_args_t *a, const char *name, const char *text, uint64_t *e9);

/* Set o->p.N from N in units of 1e-9 and validate the whole model with
 * reduced_init into *m, naming --N or --L on failure; `text` is N as the user
 * wrote it (for the message). */
int redopt_model(const cli_args_t *a, redopt_t *o, uint64_t N_e9, const char *text,
                 reduced_model_t *m);

/* The model of a command with one required --N: redopt_parse, --N, then
 * redopt_model. */
int redopt_one(const cli_args_t *a, redopt_t *o, reduced_model_t *m);


/* The model's inputs as JSON members: "L":..,"N":..,"f":..,"Q":..,"q":..
 * (N only when with_N), then "Gamma":.. when the command has one. */
void redopt_json_inputs(const aj_out_t *o, const redopt_t *r, bool with_N);

#endif
