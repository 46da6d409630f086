/* packing_content.c — see packing_content.h.  One line per field: its name,
 * its length, then its values; a field of length 0 is written as a bare
 * header, so an empty contact list still has a definite text. */
#include "packing_content.h"

static void doubles(FILE *out, const char *name, const double *v, int n)
{
    fprintf(out, "%s %d", name, n);
    for (int i = 0; i < n; i++)
        fprintf(out, " %a", v[i]);
    fputc('\n', out);
}

static void ints(FILE *out, const char *name, const int *v, int n)
{
    fprintf(out, "%s %d", name, n);
    for (int i = 0; i < n; i++)
        fprintf(out, " %d", v[i]);
    fputc('\n', out);
}

jam_status jam_packing_content_write(FILE *out, const jam_packing *pk)
{
    fprintf(out, "jam-packing-content %d\n", JAM_PACKING_CONTENT_VERSION);
    fprintf(out, "box %a\nmu %a\np_target %a\npressure %a\nconverged %d\nsteps %ld\n",
            pk->box, pk->mu, pk->p_target, pk->pressure, pk->converged, pk->steps);
    doubles(out, "x", pk->x, pk->n);
    doubles(out, "y", pk->y, pk->n);
    doubles(out, "r", pk->r, pk->n);
    doubles(out, "vx", pk->vx, pk->n);
    doubles(out, "vy", pk->vy, pk->n);
    doubles(out, "omega", pk->omega, pk->n);
    ints(out, "ci", pk->ci, pk->nc);
    ints(out, "cj", pk->cj, pk->nc);
    doubles(out, "fn", pk->fn, pk->nc);
    doubles(out, "ft", pk->ft, pk->nc);
    doubles(out, "overlap", pk->overlap, pk->nc);
    if (ferror(out))
        return JAM_FAIL(JAM_ERR_IO, "writing the packing content failed");
    return JAM_OK;
}
