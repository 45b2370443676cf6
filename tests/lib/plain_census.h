/* plain_census.h - the census of docs/model.md section 2 written the plain
 * way, column by column, for the tests to hold the engines' scans against:
 * runs of occupied columns split by two or more empty ones; runs of more
 * than one particle are clusters; the PBC holds the most particles, the
 * leftmost among equals. One copy for the tests' own lattices (a lattice_t in
 * test_cluster.c, the exact chain's cells, the reference engine's arrays),
 * each read through a column function. No doubles: it runs on the boards.
 */
#ifndef PLAIN_CENSUS_H
#define PLAIN_CENSUS_H

#include "sca/cluster.h"

/* The particles (0, 1 or 2) in column x, 0 <= x < L, of the lattice ctx. */
typedef unsigned (*plain_column_t)(const void *ctx, int x);

/* out: the clusters, their summed sizes, the PBC (count 0: none, its span
 * then 0 .. 0) and the most particles in any other cluster, of the L
 * columns column gives. */
void plain_census(plain_column_t column, const void *ctx, int L, cluster_census_t *out);

#endif
