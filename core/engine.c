/* engine.c - choosing an engine by name and running it. */
#include "engine.h"
#include "aj_config.h"
#include "aj_err.h"

/* In ANTJAM_ROM, as the console's other words: flash on the uno. */
static const char name_seq[] ANTJAM_ROM = "sequential";
static const char name_rf[] ANTJAM_ROM = "rejection-free";
static const char name_none[] ANTJAM_ROM = "";

bool eng_available(eng_kind_t kind)
{
#ifdef ANTJAM_NO_RFREE
    return kind == ENG_SEQUENTIAL;
#else
    return kind == ENG_SEQUENTIAL || kind == ENG_REJECTION_FREE;
#endif
}

const char *eng_name(eng_kind_t kind)
{
    switch (kind) {
    case ENG_SEQUENTIAL: return name_seq;
    case ENG_REJECTION_FREE: return name_rf;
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

int eng_from_name(const char *name, size_t len, eng_kind_t *kind)
{
    unsigned k;
    for (k = 0; k < ENG_KINDS; k++)
        if (eng_available((eng_kind_t)k) && same(name, len, eng_name((eng_kind_t)k))) {
            *kind = (eng_kind_t)k;
            return AJ_OK;
        }
    return AJ_ERR_ARG;
}

int eng_init(eng_t *e, eng_kind_t kind, const sca_params_t *p)
{
    int err;
    if (!eng_available(kind))
        return AJ_ERR_ARG;
#ifdef ANTJAM_NO_RFREE
    err = sca_init(&e->s, p);
#else
    err = kind == ENG_REJECTION_FREE ? rf_init(&e->rf, p) : sca_init(&e->rf.s, p);
    if (!err)
        e->kind = kind;
#endif
    return err;
}

void eng_mcs(eng_t *e)
{
#ifdef ANTJAM_NO_RFREE
    sca_mcs(&e->s);
#else
    if (e->kind == ENG_REJECTION_FREE)
        rf_mcs(&e->rf);
    else
        sca_mcs(&e->rf.s);
#endif
}
