/* sim_contact.c — the registry of contact-model pieces (see sim_contact.h). */
#include "sim_contact.h"

#include <stdio.h>
#include <string.h>

static const char *const SLOT_NAMES[JAM_NSLOTS] = {"normal", "tangential", "damping"};

/* {slot, piece, name}: the one place a piece's name is spelled. */
static const struct {
    jam_contact_slot slot;
    int piece;
    const char *name;
} PIECES[] = {
    {JAM_SLOT_NORMAL, JAM_NORMAL_HERTZ, "hertz"},
    {JAM_SLOT_NORMAL, JAM_NORMAL_LINEAR, "linear"},
    {JAM_SLOT_TANGENTIAL, JAM_TANGENTIAL_NONE, "none"},
    {JAM_SLOT_TANGENTIAL, JAM_TANGENTIAL_MINDLIN_COULOMB, "mindlin-coulomb"},
    {JAM_SLOT_DAMPING, JAM_DAMPING_NONE, "none"},
    {JAM_SLOT_DAMPING, JAM_DAMPING_DASHPOT, "dashpot"},
};

/* The built combinations, in the order of every width's table of kernels. */
#define MODEL_ROW(N, T, D) {JAM_NORMAL_##N, JAM_TANGENTIAL_##T, JAM_DAMPING_##D},
static const int MODELS[][JAM_NSLOTS] = {JAM_CONTACT_MODELS(MODEL_ROW)};
#undef MODEL_ROW

const char *jam_sim_contact_slot_name(jam_contact_slot slot)
{
    return slot >= 0 && slot < JAM_NSLOTS ? SLOT_NAMES[slot] : NULL;
}

const char *jam_sim_contact_piece_name(jam_contact_slot slot, int piece)
{
    for (size_t k = 0; k < sizeof PIECES / sizeof *PIECES; k++)
        if (PIECES[k].slot == slot && PIECES[k].piece == piece)
            return PIECES[k].name;
    return NULL;
}

const char *jam_sim_contact_name(const jam_sim_contact *m, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int slot = 0; slot < JAM_NSLOTS && used < size; slot++) {
        const char *name = jam_sim_contact_piece_name(slot, m->piece[slot]);
        used += (size_t)snprintf(buf + used, size - used, "%s%s", slot ? "+" : "",
                                 name ? name : "?");
    }
    return buf;
}

jam_status jam_sim_contact_make(int normal, int tangential, int damping, jam_sim_contact *m)
{
    const int want[JAM_NSLOTS] = {normal, tangential, damping};
    memcpy(m->piece, want, sizeof want);
    m->row = -1;
    for (int slot = 0; slot < JAM_NSLOTS; slot++)
        if (!jam_sim_contact_piece_name(slot, want[slot]))
            return JAM_FAIL(JAM_ERR_INPUT, "contact model: no %s piece number %d",
                            SLOT_NAMES[slot], want[slot]);
    for (size_t r = 0; r < sizeof MODELS / sizeof *MODELS; r++)
        if (memcmp(MODELS[r], want, sizeof want) == 0) {
            m->row = (int)r;
            return JAM_OK;
        }
    char name[JAM_CONTACT_NAME_MAX];
    return JAM_FAIL(JAM_ERR_INPUT, "contact model %s is not one that is built (sim_contact.h)",
                    jam_sim_contact_name(m, name, sizeof name));
}

jam_status jam_sim_contact_for_scene(const jam_scene *sc, jam_sim_contact *m)
{
    return jam_sim_contact_make(sc->normal_law == JAM_LAW_HERTZ ? JAM_NORMAL_HERTZ : JAM_NORMAL_LINEAR,
                                sc->mu > 0 ? JAM_TANGENTIAL_MINDLIN_COULOMB : JAM_TANGENTIAL_NONE,
                                sc->damp_contact > 0 ? JAM_DAMPING_DASHPOT : JAM_DAMPING_NONE, m);
}

jam_status jam_sim_contact_parse(const char *name, jam_sim_contact *m)
{
    int want[JAM_NSLOTS];
    const char *at = name;
    for (int slot = 0; slot < JAM_NSLOTS; slot++) {
        size_t len = strcspn(at, "+");
        want[slot] = -1;
        for (size_t k = 0; k < sizeof PIECES / sizeof *PIECES; k++)
            if (PIECES[k].slot == (jam_contact_slot)slot && strlen(PIECES[k].name) == len &&
                strncmp(PIECES[k].name, at, len) == 0)
                want[slot] = PIECES[k].piece;
        if (want[slot] < 0 || (slot < JAM_NSLOTS - 1 && at[len] != '+') ||
            (slot == JAM_NSLOTS - 1 && at[len] != '\0'))
            return JAM_FAIL(JAM_ERR_INPUT,
                            "contact model '%s': expected normal+tangential+damping, "
                            "with a known %s piece at '%.*s'",
                            name, SLOT_NAMES[slot], (int)len, at);
        at += len + (at[len] == '+');
    }
    return jam_sim_contact_make(want[0], want[1], want[2], m);
}
