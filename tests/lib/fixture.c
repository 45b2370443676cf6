/* fixture.c - an SCA on a hand-made lattice, steered cell by cell, for the
 * rule and observable tests (fixture.h says how). */
#include "fixture.h"
#include "base/aj_err.h"
#include "unit.h"

void fixture_empty(sca_t *s, uint16_t L, prob_t Q, prob_t q, prob_t f, uint64_t seed)
{
    sca_params_t p;
    fixture_params(&p, L, 1, Q, q, f, seed);
    p.init = SCA_INIT_RANDOM;
    if (sca_init(s, &p) != AJ_OK)
        UT_FAIL_SOFT("setup: sca_init refused");
    lattice_clear(&s->lat, L);
}

#ifndef ANTJAM_NO_RFREE
void fixture_rfree_like(rfree_t *rf, const sca_t *s)
{
    if (rfree_init(rf, &s->p) != AJ_OK)
        UT_FAIL_SOFT("setup: rfree_init refused");
}
#endif

bool fixture_clear_from(const lattice_t *lat, int x0)
{
    int p, y, x;
    for (p = 0; p < LATTICE_PLANES; p++)
        for (y = 0; y < 2; y++)
            for (x = x0; x < LATTICE_WORDS * LATTICE_WBITS; x++)
                if (lattice_get(lat, p, y, x))
                    return false;
    return true;
}

void fixture_place(lattice_t *lat, int y, int x, int d)
{
    lattice_set(lat, LATTICE_OCC, y, x);
    if (d > 0)
        lattice_set(lat, LATTICE_DIR, y, x);
    else
        lattice_clr(lat, LATTICE_DIR, y, x);
}

void fixture_draw(lattice_t *lat, const char *lane0, const char *lane1)
{
    const char *lane[2] = {lane0, lane1};
    int y, x;
    for (y = 0; y < 2; y++)
        for (x = 0; lane[y][x] != '\0'; x++)
            if (lane[y][x] != '.')
                fixture_place(lat, y, x, lane[y][x] == '>' ? 1 : -1);
}

rng_t fixture_aim(sca_t *s, int y, int x, prob_t p, bool outcome)
{
    uint32_t cell = (uint32_t)(y * s->p.L + x);
    for (;;) {
        rng_t c = s->rng;
        if (rng_below(&c, s->cells) == cell) {
            rng_t after_pick = c;
            if (p == 0 || p >= RNG_PROB_ONE || rng_bernoulli(&c, p) == outcome)
                return after_pick;
        }
        (void)rng_next(&s->rng);
    }
}
