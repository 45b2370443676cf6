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
