/* plain_moves.h - step 2 of docs/model.md section 1 written the plain way:
 * the five candidate cells of a particle, in the order they are tried. One
 * copy for the tests' own transcriptions of the rules (the reference
 * engine, the exact chain, the rule tests' hand-made lattices); header only,
 * no tables and no doubles: it runs on the boards. (The benchmark's
 * baseline, tests/bench/baseline.c, keeps its own: its code is what is
 * timed.)
 */
#ifndef PLAIN_MOVES_H
#define PLAIN_MOVES_H

#define PLAIN_CANDIDATES 5u

/* Candidate k of a particle at (y, x) with direction d (+1 right, -1 left):
 * 0 forward, 1 diagonally forward, 2 the side cell, 3 diagonally backward,
 * 4 backward; (*cy, *cx), which may lie outside the lattice. */
static inline void plain_candidate(unsigned k, int y, int x, int d, int *cy, int *cx)
{
    *cy = k >= 1u && k <= 3u ? 1 - y : y;
    *cx = x + (k < 2u ? d : k == 2u ? 0 : -d);
}

#endif
