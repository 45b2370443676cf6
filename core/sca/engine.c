/* engine.c - choosing an engine by name and running it. */
#include "sca/engine.h"
#include "base/aj_config.h"
#include "base/aj_err.h"

/* In ANTJAM_ROM, as the console's other words: flash on the uno. */
static const char name_seq[] ANTJAM_ROM = "sequential";
static const char name_rf[] ANTJAM_ROM = "rejection-free";
static const char name_none[] ANTJAM_ROM = "";

bool engine_available(engine_kind_t kind)
{
#ifdef ANTJAM_NO_RFREE
    return kind == ENGINE_SEQUENTIAL;
#else
    return kind == ENGINE_SEQUENTIAL || kind == ENGINE_RFREE;
#endif
}

const char *engine_name(engine_kind_t kind)
{
    switch (kind) {
    case ENGINE_SEQUENTIAL: return name_seq;
    case ENGINE_RFREE: return name_rf;
    default: return name_none;
    }
}

/* Whether a[0 .. len) is the ANTJAM_ROM string b. */
static bool same(const char *a, size_t len, const char *b)
{
    size_t i;
    char ch;
    for (i = 0; i < len; i++) {
        ch = (char)ANTJAM_ROM_READ_U8(b + i);
        if (!ch || a[i] != ch)
            return false;
    }
    return ANTJAM_ROM_READ_U8(b + len) == '\0';
}

int engine_from_name(const char *name, size_t len, engine_kind_t *kind)
{
    unsigned k;
    for (k = 0; k < ENGINE_KINDS; k++)
        if (engine_available((engine_kind_t)k) && same(name, len, engine_name((engine_kind_t)k))) {
            *kind = (engine_kind_t)k;
            return AJ_OK;
        }
    return AJ_ERR_ARG;
}

int engine_init(engine_t *e, engine_kind_t kind, const sca_params_t *p)
{
    int err;
    if (!engine_available(kind))
        return AJ_ERR_ARG;
#ifdef ANTJAM_NO_RFREE
    err = sca_init(&e->s, p);
#else
    err = kind == ENGINE_RFREE ? rfree_init(&e->rf, p) : sca_init(&e->rf.s, p);
    if (!err)
        e->kind = kind;
#endif
    return err;
}

void engine_mcs(engine_t *e)
{
#ifdef ANTJAM_NO_RFREE
    sca_mcs(&e->s);
#else
    if (e->kind == ENGINE_RFREE)
        rfree_mcs(&e->rf);
    else
        sca_mcs(&e->rf.s);
#endif
}
