/* mfpt_reduced.h - the paper's reduced model as a diffusion for mfpt.h: the
 * drift D(n) of core/reduced/reduced.h, the same fixed-point values the
 * Langevin runs step with, and a constant Gamma. Owns mfpt_reduced_t.
 *
 * D's error, for mfpt.h's (c): reduced_drift is within 2.5e-10 of the drift
 * of the rounded parameters; c is rounded to 2^-33, which moves alpha
 * (at most c / 2) by at most 2^-34; n is rounded to Q32, by at most 2^-33,
 * which moves D by at most 2^-33 max|D'|, max|D'| <= 2v / (2L - N) + 0.06 c
 * (the reaching rate's slope at n = N, and 1.85 * 20 c 10^-2.85 of alpha's).
 * |D| <= 2v + c / 2. The jump of alpha at n = 10 is the model's one break.
 */
#ifndef MFPT_REDUCED_H
#define MFPT_REDUCED_H

#include "mfpt.h"
#include "reduced/reduced.h"

typedef struct {
    reduced_model_t m;
    double gamma;
    double breaks[1];
} mfpt_reduced_t;

/* The diffusion of model m (reduced_init'ed) with noise gamma > 0 into *out,
 * which points into *r (keep r while out is used). */
void mfpt_reduced(mfpt_reduced_t *r, const reduced_model_t *m, double gamma, mfpt_model_t *out);

#endif
