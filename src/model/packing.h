/* packing.h — one static (or in-progress) 2D packing in memory, and its
 * self-describing HDF5 file (format "jam-packing", version
 * JAM_PACKING_VERSION; layout in docs/FORMATS.md section 1).
 *
 * A packing owns its arrays.  Contacts are stored with ci < cj, sorted by
 * (ci, cj); forces are the elastic parts only (no dashpot contribution). */
#ifndef JAM_PACKING_H
#define JAM_PACKING_H

#include <stddef.h>

#include "status.h"

#define JAM_PACKING_FORMAT "jam-packing"
#define JAM_PACKING_VERSION 2   /* 2: every dataset chunked with a Fletcher32 checksum */

/* Free-form provenance: every scene parameter and run setting as text,
 * written as string attributes of /parameters, read back in file order. */
typedef struct {
    int n;
    char **key;
    char **value;
} jam_packing_meta;

typedef struct {
    int n;                 /* particles                                   */
    double box;            /* periodic square box edge L (lengths in <d>) */
    double *x, *y;         /* centres in [0, L)                           */
    double *r;             /* radii                                       */
    double *vx, *vy;       /* velocities                                  */
    double *omega;         /* spins about z (all 0 if frictionless)       */

    int nc;                /* contacts                                    */
    int *ci, *cj;          /* particle indices, ci < cj, sorted           */
    double *fn;            /* elastic normal force magnitude (> 0)        */
    double *ft;            /* signed tangential force on ci along t       */
    double *overlap;       /* delta = Ri + Rj - |l| (> 0)                 */

    double mu;             /* Coulomb friction coefficient (0: none)      */
    double p_target;       /* dimensionless target pressure p/(E<d>)      */
    double pressure;       /* measured p = sum |l| F_n / (2 L^2)          */
    int converged;         /* 1 if the stopping rule held, 0 otherwise    */
    long steps;            /* integration steps taken                     */

    jam_packing_meta meta;         /* parameters and provenance                   */
} jam_packing;

/* Allocate zeroed arrays for n particles and nc contacts (either may be 0). */
jam_status jam_packing_alloc(jam_packing *pk, int n, int nc);
/* Re-size only the contact arrays (contents discarded). */
jam_status jam_packing_alloc_contacts(jam_packing *pk, int nc);
void jam_packing_free(jam_packing *pk);

jam_status jam_packing_meta_set(jam_packing_meta *m, const char *key, const char *value);
jam_status jam_packing_meta_setf(jam_packing_meta *m, const char *key, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
const char *jam_packing_meta_get(const jam_packing_meta *m, const char *key); /* NULL if absent */
void jam_packing_meta_free(jam_packing_meta *m);

/* Write atomically (PATH.tmp.<pid>, fsync, rename).  No timestamps: the same
 * packing gives the same bytes. */
jam_status jam_packing_write(const char *path, const jam_packing *pk);
/* Read a packing file; refuses other formats and unknown versions, naming
 * what it found.  On failure *pk is left empty. */
jam_status jam_packing_read(const char *path, jam_packing *pk);

#endif
