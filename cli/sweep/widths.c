/* widths.c - which multispin widths this build has and this CPU runs. */
#include "sweep/widths.h"
#include <stdio.h>

extern const widths_engine_t widths_native;
#ifdef WIDTHS_HAVE_128
extern const widths_engine_t widths_ms128;
#endif
#ifdef WIDTHS_HAVE_256
extern const widths_engine_t widths_ms256;
#endif
#ifdef WIDTHS_HAVE_512
extern const widths_engine_t widths_ms512;
#endif

/* Every width built, narrowest first. */
static const widths_engine_t *const all[] = {
    &widths_native,
#ifdef WIDTHS_HAVE_128
    &widths_ms128,
#endif
#ifdef WIDTHS_HAVE_256
    &widths_ms256,
#endif
#ifdef WIDTHS_HAVE_512
    &widths_ms512,
#endif
};
#define NALL (sizeof all / sizeof all[0])

/* Whether this CPU has the instructions width `bits` was built with. */
static int cpu_has(unsigned bits)
{
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
    if (bits == 256)
        return __builtin_cpu_supports("avx2");
    if (bits == 512)
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
#endif
    (void)bits;
    return 1;
}

static const widths_engine_t *built(unsigned bits)
{
    unsigned i;
    for (i = 0; i < NALL; i++)
        if (all[i]->bits == bits)
            return all[i];
    return NULL;
}

const widths_engine_t *widths_get(unsigned bits)
{
    const widths_engine_t *e = built(bits);
    return e && cpu_has(bits) ? e : NULL;
}

const char *widths_why(unsigned bits)
{
    if (!built(bits))
        return "this build has no multispin words that wide";
    if (bits == 512)
        return "this CPU has no AVX-512 (F and DQ)";
    if (bits == 256)
        return "this CPU has no AVX2";
    return "this CPU cannot run them";
}

const widths_engine_t *widths_for_lanes(unsigned lanes)
{
    const widths_engine_t *best = all[0];
    unsigned i;
    for (i = 0; i < NALL; i++)
        if (cpu_has(all[i]->bits)) {
            best = all[i];
            if (all[i]->lanes >= lanes)
                break;
        }
    return best;
}

const char *widths_built(void)
{
    static char text[32];
    size_t n = 0;
    unsigned i;
    if (text[0])
        return text;
    for (i = 0; i < NALL && n < sizeof text; i++)
        n += (size_t)snprintf(text + n, sizeof text - n, "%s%u", i ? ", " : "", all[i]->bits);
    return text;
}
