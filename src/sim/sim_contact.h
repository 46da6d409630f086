/* sim_contact.h — the contact model as four slots, in the manner of LAMMPS
 * GRANULAR's sub-models: a normal law, a tangential law, a damping law and
 * a rolling resistance, each picked by name from a small registry, `none`
 * being a real choice (its code is absent from the kernel, not skipped at
 * run time).
 *
 *   slot        pieces              header (always_inline functions)
 *   normal      hertz, linear       contact/normal_hertz.h, contact/normal_linear.h
 *   tangential  mindlin-coulomb,    contact/tangential_mindlin_coulomb.h
 *               none
 *   damping     dashpot, none       contact/damping_dashpot.h
 *   rolling     elastic-plastic,    contact/rolling_elastic_plastic.h
 *               none
 *
 * Each piece registers itself in its own header (its name, the doubles of
 * history it keeps per contact, the scene keys it reads); contact/pieces.h
 * lists the pieces and the combinations that are built (JAM_CONTACT_MODELS).
 * A model's name, written into packings and events, is its pieces' names
 * joined by '+' ("hertz+mindlin-coulomb+dashpot", "hertz+none+none"); a
 * rolling slot at `none` is left out of it, so the models that were there
 * before it keep their names. */
#ifndef JAM_SIM_CONTACT_H
#define JAM_SIM_CONTACT_H

#include <stddef.h>

#include "scene.h"
#include "status.h"

#include "contact/pieces.h"

typedef enum {
    JAM_SLOT_NORMAL,
    JAM_SLOT_TANGENTIAL,
    JAM_SLOT_DAMPING,
    JAM_SLOT_ROLLING,
    JAM_NSLOTS
} jam_contact_slot;

/* The pieces, JAM_<SLOT>_<PIECE> (the values of jam_sim_contact's piece[]):
 * one number per piece, over all slots. */
#define JAM_PIECE_ENUM(SLOT, PIECE) JAM_##SLOT##_##PIECE,
enum { JAM_CONTACT_PIECES(JAM_PIECE_ENUM) JAM_NPIECES };
#undef JAM_PIECE_ENUM

/* Most scene keys of one piece, and most history doubles of a model. */
#define JAM_PIECE_PARAMS_MAX 4
#define JAM_HISTORY_MAX 8

/* One model: the piece chosen in each slot, and its row in JAM_CONTACT_MODELS
 * (the index into every width's table of kernels); where each piece's
 * history doubles start among the model's `history` per contact; and, from a
 * scene (jam_sim_contact_for_scene), the values of the keys each piece
 * declares, in its order. */
typedef struct {
    int piece[JAM_NSLOTS];
    int row;
    int history_at[JAM_NSLOTS];
    int history;
    double param[JAM_NSLOTS][JAM_PIECE_PARAMS_MAX];
} jam_sim_contact;

#define JAM_CONTACT_NAME_MAX 64

/* The name of a slot ("normal", ...) and of one of its pieces; NULL when
 * there is no such piece. */
const char *jam_sim_contact_slot_name(jam_contact_slot slot);
const char *jam_sim_contact_piece_name(jam_contact_slot slot, int piece);
/* A piece's registration: the doubles of history it keeps per contact and
 * the scene keys it reads (space-separated, in the order of its param[]);
 * -1 / NULL when there is no such piece. */
int jam_sim_contact_piece_history(jam_contact_slot slot, int piece);
const char *jam_sim_contact_piece_keys(jam_contact_slot slot, int piece);

/* The model for the pieces given (piece[slot], JAM_NSLOTS of them), its
 * history layout set and its parameters zero: a bad input naming the
 * combination when it is not one of JAM_CONTACT_MODELS (or a piece does not
 * exist). */
jam_status jam_sim_contact_make(const int piece[JAM_NSLOTS], jam_sim_contact *m);
/* The model a scene calls for, with its pieces' parameters from the scene:
 * its normal_law; mindlin-coulomb when mu > 0, else none; a dashpot when
 * damp_contact > 0, else none; elastic-plastic rolling when mu > 0 and
 * mu_roll > 0, else none. */
jam_status jam_sim_contact_for_scene(const jam_scene *sc, jam_sim_contact *m);
/* A model by its name ("linear+none+dashpot", "hertz+mindlin-coulomb+none+
 * elastic-plastic"; a missing rolling part is `none`). */
jam_status jam_sim_contact_parse(const char *name, jam_sim_contact *m);
/* Its name, in buf (size at least JAM_CONTACT_NAME_MAX). */
const char *jam_sim_contact_name(const jam_sim_contact *m, char *buf, size_t size);

#endif
