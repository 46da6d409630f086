/* sim_contact.c — the registry of contact-model pieces (see sim_contact.h):
 * made from the pieces' own registrations (contact/pieces.h). */
#include "sim_contact.h"

#include <stdio.h>
#include <string.h>

static const char *const SLOT_NAMES[JAM_NSLOTS] = {"normal", "tangential", "damping", "rolling"};

typedef struct {
    jam_contact_slot slot;
    int piece;
    const char *name;
    int history;        /* doubles of history per contact */
    const char *keys;   /* the scene keys it reads, in the order of its param[] */
} piece_row;

/* One row per piece, from its registration line JAM_PIECE_<SLOT>_<PIECE>. */
#define PIECE_ROW(SLOT, PIECE) {JAM_SLOT_##SLOT, JAM_##SLOT##_##PIECE, JAM_PIECE_##SLOT##_##PIECE},
static const piece_row PIECES[] = {JAM_CONTACT_PIECES(PIECE_ROW)};
#undef PIECE_ROW

/* The built combinations, in the order of every width's table of kernels. */
#define MODEL_ROW(N, T, D, R) {JAM_NORMAL_##N, JAM_TANGENTIAL_##T, JAM_DAMPING_##D, JAM_ROLLING_##R},
static const int MODELS[][JAM_NSLOTS] = {JAM_CONTACT_MODELS(MODEL_ROW)};
#undef MODEL_ROW

static const piece_row *find_piece(jam_contact_slot slot, int piece)
{
    for (size_t k = 0; k < sizeof PIECES / sizeof *PIECES; k++)
        if (PIECES[k].slot == slot && PIECES[k].piece == piece)
            return &PIECES[k];
    return NULL;
}

const char *jam_sim_contact_slot_name(jam_contact_slot slot)
{
    return slot >= 0 && slot < JAM_NSLOTS ? SLOT_NAMES[slot] : NULL;
}

const char *jam_sim_contact_piece_name(jam_contact_slot slot, int piece)
{
    const piece_row *r = find_piece(slot, piece);
    return r ? r->name : NULL;
}

int jam_sim_contact_piece_history(jam_contact_slot slot, int piece)
{
    const piece_row *r = find_piece(slot, piece);
    return r ? r->history : -1;
}

const char *jam_sim_contact_piece_keys(jam_contact_slot slot, int piece)
{
    const piece_row *r = find_piece(slot, piece);
    return r ? r->keys : NULL;
}

const char *jam_sim_contact_name(const jam_sim_contact *m, char *buf, size_t size)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int slot = 0; slot < JAM_NSLOTS && used < size; slot++) {
        if (slot == JAM_SLOT_ROLLING && m->piece[slot] == JAM_ROLLING_NONE)
            continue;   /* the names from before the rolling slot */
        const char *name = jam_sim_contact_piece_name(slot, m->piece[slot]);
        used += (size_t)snprintf(buf + used, size - used, "%s%s", slot ? "+" : "",
                                 name ? name : "?");
    }
    return buf;
}

jam_status jam_sim_contact_make(const int piece[JAM_NSLOTS], jam_sim_contact *m)
{
    memset(m, 0, sizeof *m);
    memcpy(m->piece, piece, sizeof m->piece);
    m->row = -1;
    for (int slot = 0; slot < JAM_NSLOTS; slot++) {
        const int h = jam_sim_contact_piece_history(slot, piece[slot]);
        if (h < 0)
            return JAM_FAIL(JAM_ERR_INPUT, "contact model: no %s piece number %d",
                            SLOT_NAMES[slot], piece[slot]);
        m->history_at[slot] = m->history;
        m->history += h;
    }
    if (m->history > JAM_HISTORY_MAX)   /* a registration error, caught by the tests */
        return JAM_FAIL(JAM_ERR_INPUT, "contact model: %d history doubles, at most %d",
                        m->history, JAM_HISTORY_MAX);
    for (size_t r = 0; r < sizeof MODELS / sizeof *MODELS; r++)
        if (memcmp(MODELS[r], m->piece, sizeof m->piece) == 0) {
            m->row = (int)r;
            return JAM_OK;
        }
    char name[JAM_CONTACT_NAME_MAX];
    return JAM_FAIL(JAM_ERR_INPUT, "contact model %s is not one that is built (contact/pieces.h)",
                    jam_sim_contact_name(m, name, sizeof name));
}

/* Each piece's parameters: the scene's values of the keys it declares. */
static jam_status piece_params(const jam_scene *sc, jam_sim_contact *m)
{
    for (int slot = 0; slot < JAM_NSLOTS; slot++) {
        const char *keys = jam_sim_contact_piece_keys(slot, m->piece[slot]);
        char buf[256], *save = NULL;
        snprintf(buf, sizeof buf, "%s", keys);
        int k = 0;
        for (char *key = strtok_r(buf, " ", &save); key; key = strtok_r(NULL, " ", &save), k++) {
            if (k >= JAM_PIECE_PARAMS_MAX)
                return JAM_FAIL(JAM_ERR_INPUT, "%s piece %s: more than %d scene keys",
                                SLOT_NAMES[slot], jam_sim_contact_piece_name(slot, m->piece[slot]),
                                JAM_PIECE_PARAMS_MAX);
            jam_status st = jam_scene_number(sc, key, &m->param[slot][k]);
            if (st)
                return st;
        }
    }
    return JAM_OK;
}

jam_status jam_sim_contact_for_scene(const jam_scene *sc, jam_sim_contact *m)
{
    const int piece[JAM_NSLOTS] = {
        sc->normal_law == JAM_LAW_HERTZ ? JAM_NORMAL_HERTZ : JAM_NORMAL_LINEAR,
        sc->mu > 0 ? JAM_TANGENTIAL_MINDLIN_COULOMB : JAM_TANGENTIAL_NONE,
        sc->damp_contact > 0 ? JAM_DAMPING_DASHPOT : JAM_DAMPING_NONE,
        sc->mu > 0 && sc->mu_roll > 0 ? JAM_ROLLING_ELASTIC_PLASTIC : JAM_ROLLING_NONE,
    };
    jam_status st = jam_sim_contact_make(piece, m);
    return st ? st : piece_params(sc, m);
}

jam_status jam_sim_contact_parse(const char *name, jam_sim_contact *m)
{
    int want[JAM_NSLOTS];
    const char *at = name;
    for (int slot = 0; slot < JAM_NSLOTS; slot++) {
        if (slot == JAM_SLOT_ROLLING && at[-1] != '+') {
            want[slot] = JAM_ROLLING_NONE;   /* a name from before the rolling slot */
            break;
        }
        size_t len = strcspn(at, "+");
        want[slot] = -1;
        for (size_t k = 0; k < sizeof PIECES / sizeof *PIECES; k++)
            if (PIECES[k].slot == (jam_contact_slot)slot && strlen(PIECES[k].name) == len &&
                strncmp(PIECES[k].name, at, len) == 0)
                want[slot] = PIECES[k].piece;
        const int last = slot == JAM_NSLOTS - 1;
        if (want[slot] < 0 || (slot < JAM_SLOT_DAMPING && at[len] != '+') ||
            (last && at[len] != '\0'))
            return JAM_FAIL(JAM_ERR_INPUT,
                            "contact model '%s': expected normal+tangential+damping[+rolling], "
                            "with a known %s piece at '%.*s'",
                            name, SLOT_NAMES[slot], (int)len, at);
        at += len + (at[len] == '+');
    }
    return jam_sim_contact_make(want, m);
}
