/* engine.h - the SCA's engines behind one interface: the sequential engine
 * (sca.h, the paper's random-sequential update) and the rejection-free one
 * (rfree.h). Both run the same Markov chain and keep their state, stream and
 * counters in an sca_t, which eng_sca returns for report.h and the callers.
 * Owns eng_t and eng_kind_t.
 */
#ifndef ENGINE_H
#define ENGINE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "rfree.h"
#include "sca.h"

typedef enum {
    ENG_SEQUENTIAL = 0,     /* sca_mcs: 2L updates, each on a random cell */
    ENG_REJECTION_FREE = 1, /* rf_mcs: only the updates that change something */
    ENG_KINDS = 2
} eng_kind_t;

typedef struct {
#ifdef ANTJAM_NO_RFREE
    sca_t s; /* the sequential engine, the only kind */
#else
    eng_kind_t kind;
    rf_t rf; /* the sequential engine uses rf.s alone */
#endif
} eng_t;

/* true when this build has the engine (ANTJAM_NO_RFREE drops the
 * rejection-free one). */
bool eng_available(eng_kind_t kind);

/* "sequential", "rejection-free"; "" for anything else. An ANTJAM_ROM string
 * (fmt_str_rom prints it on every board; on the host it is a plain string). */
const char *eng_name(eng_kind_t kind);

/* The engine named by the first len characters of name, into *kind:
 * AJ_OK, or AJ_ERR_ARG for a name that is not an engine of this build. */
int eng_from_name(const char *name, size_t len, eng_kind_t *kind);

/* Validate, then start the engine from the initial condition. The same
 * parameters give the same initial lattice with either engine. On an error
 * e is untouched. */
int eng_init(eng_t *e, eng_kind_t kind, const sca_params_t *p);

/* One MCS of the engine, then the snapshot. */
void eng_mcs(eng_t *e);

/* The state and counters. */
static inline sca_t *eng_sca(eng_t *e)
{
#ifdef ANTJAM_NO_RFREE
    return &e->s;
#else
    return &e->rf.s;
#endif
}
static inline const sca_t *eng_sca_const(const eng_t *e)
{
#ifdef ANTJAM_NO_RFREE
    return &e->s;
#else
    return &e->rf.s;
#endif
}

#endif
