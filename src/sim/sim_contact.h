/* sim_contact.h — the contact model as three slots, in the manner of LAMMPS
 * GRANULAR's sub-models: a normal law, a tangential law and a damping law,
 * each picked by name from a small registry, `none` being a real choice
 * (its code is absent from the kernel, not skipped at run time).
 *
 *   slot        pieces              header (one always_inline function each)
 *   normal      hertz, linear       contact/normal_hertz.h, contact/normal_linear.h
 *   tangential  mindlin-coulomb,    contact/tangential_mindlin_coulomb.h
 *               none
 *   damping     dashpot, none       contact/damping_dashpot.h
 *
 * JAM_CONTACT_MODELS lists the combinations that are built: it makes the
 * dispatch table of every vector width (sim_kernels.c), and a combination not
 * in it is refused.  A model's name, written into packings and events, is its
 * pieces' names joined by '+' ("hertz+mindlin-coulomb+dashpot",
 * "hertz+none+none"). */
#ifndef JAM_SIM_CONTACT_H
#define JAM_SIM_CONTACT_H

#include <stddef.h>

#include "scene.h"
#include "status.h"

typedef enum { JAM_SLOT_NORMAL, JAM_SLOT_TANGENTIAL, JAM_SLOT_DAMPING, JAM_NSLOTS } jam_contact_slot;

/* The pieces of each slot (the values of jam_sim_contact's fields). */
enum { JAM_NORMAL_HERTZ, JAM_NORMAL_LINEAR };
enum { JAM_TANGENTIAL_NONE, JAM_TANGENTIAL_MINDLIN_COULOMB };
enum { JAM_DAMPING_NONE, JAM_DAMPING_DASHPOT };

/* Every combination that has a kernel: X(normal, tangential, damping), the
 * suffixes of the enums above.  Adding a piece: its header, its enum value,
 * its row in the registry (sim_contact.c), and the rows here it may join. */
#define JAM_CONTACT_MODELS(X)                    \
    X(HERTZ, NONE, NONE)                         \
    X(HERTZ, NONE, DASHPOT)                      \
    X(HERTZ, MINDLIN_COULOMB, NONE)              \
    X(HERTZ, MINDLIN_COULOMB, DASHPOT)           \
    X(LINEAR, NONE, NONE)                        \
    X(LINEAR, NONE, DASHPOT)                     \
    X(LINEAR, MINDLIN_COULOMB, NONE)             \
    X(LINEAR, MINDLIN_COULOMB, DASHPOT)

/* One model: the piece chosen in each slot, and its row in JAM_CONTACT_MODELS
 * (the index into every width's table of kernels). */
typedef struct {
    int piece[JAM_NSLOTS];
    int row;
} jam_sim_contact;

#define JAM_CONTACT_NAME_MAX 64

/* The name of a slot ("normal", ...) and of one of its pieces; NULL when
 * there is no such piece. */
const char *jam_sim_contact_slot_name(jam_contact_slot slot);
const char *jam_sim_contact_piece_name(jam_contact_slot slot, int piece);

/* The model for the pieces given: a bad input naming the combination when it
 * is not one of JAM_CONTACT_MODELS (or a piece does not exist). */
jam_status jam_sim_contact_make(int normal, int tangential, int damping, jam_sim_contact *m);
/* The model a scene calls for: its normal_law; mindlin-coulomb when mu > 0,
 * else none; a dashpot when damp_contact > 0, else none. */
jam_status jam_sim_contact_for_scene(const jam_scene *sc, jam_sim_contact *m);
/* A model by its name ("linear+none+dashpot"). */
jam_status jam_sim_contact_parse(const char *name, jam_sim_contact *m);
/* Its name, in buf (size at least JAM_CONTACT_NAME_MAX). */
const char *jam_sim_contact_name(const jam_sim_contact *m, char *buf, size_t size);

#endif
