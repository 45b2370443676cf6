/* record.h - a finished SCA run as one record: its parameters and observables
 * as a CSV row (antjam sweep) or a JSON object (antjam sca --json), both from
 * one list of columns so the two never disagree; and a stats line as JSON.
 *
 * Derived values are exact ratios of the integer counts rounded half up to 9
 * decimals, trailing zeros trimmed (fmt.h); probabilities print as the
 * 9-decimal value they were parsed from (0.95, not 0.949999999).
 */
#ifndef RECORD_H
#define RECORD_H

#include <stdbool.h>
#include <stdint.h>
#include "sca/engine.h"
#include "text/fmt.h"
#include "base/rng.h"
#include "sca/sca.h"

/* What the record's columns mean, for the help of the commands that print
 * them (antjam sweep's CSV, antjam sca's summary and JSON, antjam lifetimes'
 * parameters): a name or a few a line, then the meaning, in the words of
 * docs/model.md, section 2. The parameters L .. engine; */
#define RECORD_PARAMS_HELP                                                             \
    "  L, N            lane length; number of particles\n"                              \
    "  rho             density N / (2L), as run\n"                                      \
    "  f, Q, q         evaporation probability; move probabilities onto a cell\n"       \
    "                  with pheromone and onto one without\n"                           \
    "  mcs, burn       the measurement window and the burn-in before it, in MCS\n"      \
    "                  (one Monte Carlo step is 2L elementary updates)\n"               \
    "  seed            the seed of the run's random stream\n"                           \
    "  init, engine    the initial condition; the engine that ran\n"

/* the observables and counts J .. leaving_events; */
#define RECORD_OBS_HELP                                                                \
    "  J               flux: flux events (a leftward particle reaching x = 0) per\n"    \
    "                  MCS, over the whole lattice\n"                                   \
    "  v               mean velocity: successful moves per particle per MCS\n"          \
    "  S               mean cluster size in columns (a cluster: occupied columns\n"     \
    "                  with gaps of at most one empty column, 2 particles or more)\n"   \
    "                  over the clusters after each MCS, then over the window\n"        \
    "  n_bar           mean particles in the path-blocking cluster (PBC: the\n"         \
    "                  cluster holding the most), sampled after each MCS\n"             \
    "  T_leaving       MCS per leaving event (a move out of the PBC's span)\n"          \
    "  flux_events, moves, leaving_events\n"                                            \
    "                  the window's counts of flux events, moves, leaving events\n"

/* all of the CSV's columns. */
#define RECORD_COLUMNS_HELP RECORD_PARAMS_HELP RECORD_OBS_HELP

/* The JSON record's raw counts beyond the CSV's columns, for its help. */
#define RECORD_JSON_HELP                                                               \
    "  cluster_sum     the clusters present after each MCS, summed over the window\n"   \
    "  size_sum        their sizes in columns, summed likewise\n"                       \
    "  n_sum, s_sum    n(t) and round(S(t) 2^16), summed likewise: n_bar is\n"          \
    "                  n_sum / mcs, S is s_sum / (2^16 mcs)\n"                          \
    "  updates         elementary updates in the window, 2L mcs\n"

/* "\"name\":" after sep, a JSON object's key (sep "{" for the first, "," after). */
void record_key(const aj_out_t *o, const char *sep, const char *name);

/* A probability or a 1e-9 decimal (parse.h, PARSE_E9) as it was given, 9
 * decimals with trailing zeros trimmed: 0.95, not 0.949999999. */
void record_prob(const aj_out_t *o, prob_t p);
void record_e9(const aj_out_t *o, uint64_t v);

/* The CSV header line: L,N,rho,f,Q,q,mcs,burn,seed,init,engine,J,v,S,n_bar,
 * T_leaving,flux_events,moves,leaving_events */
void record_csv_header(const aj_out_t *o);

/* The header's names without the newline, for a caller that appends more. */
void record_csv_names(const aj_out_t *o);

/* One row's values without the newline (record_csv_row's with ms false,
 * record_csv_row_ms's with ms true, eng then unused), for a caller that appends
 * more columns. */
void record_csv_values(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, bool ms,
                    uint64_t burn, const sca_counts_t *c);

/* One CSV row of a run of engine eng (T_leaving empty when there was no
 * leaving event). */
void record_csv_row(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, uint64_t burn,
                 const sca_counts_t *c);

/* One CSV row of a slot of the multispin engine (core/sca/multispin.h): engine
 * "multispin", and T_leaving and leaving_events empty (not measured). */
void record_csv_row_ms(const aj_out_t *o, const sca_params_t *p, uint64_t burn,
                    const sca_counts_t *c);

/* One JSON object on one line: the CSV's columns plus cluster_sum, size_sum,
 * n_sum, s_sum and updates (T_leaving null when undefined). */
void record_json(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, uint64_t burn,
              const sca_counts_t *c);

/* record_json's object left open after its last value, for a caller that
 * adds its own keys (record_key(o, ",", ...)) and then "}\n". */
void record_json_open(const aj_out_t *o, const sca_params_t *p, engine_kind_t eng, uint64_t burn,
                      const sca_counts_t *c);

/* A stats line as JSON, {"t":..,"J":..,"v":..,"S":..,"n":..}, with the
 * decimals of report_line, over the interval counts d. */
void record_json_line(const aj_out_t *o, uint64_t t, unsigned N, const sca_counts_t *d);

#endif
