/* engine.h - the SCA's engines behind one interface: the sequential engine
 * (sca.h, the paper's random-sequential update) and the rejection-free one
 * (rfree.h). Both run the same Markov chain and keep their state, stream and
 * counters in an sca_t, which engine_sca returns for report.h and the callers.
 * Owns engine_t and engine_kind_t.
 */
#ifndef ENGINE_H
#define ENGINE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "sca/rfree.h"
#include "sca/sca.h"

typedef enum {
    ENGINE_SEQUENTIAL = 0,     /* sca_mcs: 2L updates, each on a random cell */
    ENGINE_RFREE = 1, /* rfree_mcs: only the updates that change something */
    ENGINE_KINDS = 2
} engine_kind_t;

typedef struct {
#ifdef ANTJAM_NO_RFREE
    sca_t s; /* the sequential engine, the only kind */
#else
    engine_kind_t kind;
    rfree_t rf; /* the sequential engine uses rf.s alone */
#endif
} engine_t;

/* true when this build has the engine (ANTJAM_NO_RFREE drops the
 * rejection-free one). */
bool engine_available(engine_kind_t kind);

/* "sequential", "rejection-free"; "" for anything else. An ANTJAM_ROM string
 * (fmt_str_rom prints it on every board; on the host it is a plain string). */
const char *engine_name(engine_kind_t kind);

/* The engine named by the first len characters of name, into *kind:
 * AJ_OK, or AJ_ERR_ARG for a name that is not an engine of this build. */
int engine_from_name(const char *name, size_t len, engine_kind_t *kind);

/* Validate, then start the engine from the initial condition. The same
 * parameters give the same initial lattice with either engine. On an error
 * e is untouched. */
int engine_init(engine_t *e, engine_kind_t kind, const sca_params_t *p);

/* One MCS of the engine, then the snapshot. */
void engine_mcs(engine_t *e);

/* The state and counters. */
static inline sca_t *engine_sca(engine_t *e)
{
#ifdef ANTJAM_NO_RFREE
    return &e->s;
#else
    return &e->rf.s;
#endif
}
static inline const sca_t *engine_sca_const(const engine_t *e)
{
#ifdef ANTJAM_NO_RFREE
    return &e->s;
#else
    return &e->rf.s;
#endif
}

#endif
