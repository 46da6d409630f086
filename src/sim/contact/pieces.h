/* contact/pieces.h — the registry of contact pieces: every piece's header,
 * the list of pieces by slot, and the combinations that are built.
 *
 * A piece lives in its own header, contact/<slot>_<piece>.h, which declares
 * in one line (JAM_PIECE_<SLOT>_<PIECE>) its name, the doubles of history it
 * keeps per contact and the scene keys it reads; the simulator gives it the
 * values of those keys (jam_sim_contact.param, in the order declared) and the
 * index of its first history double (jam_sim_contact.history_at), and the
 * neighbour list and the checkpoint carry as many history doubles as the
 * chosen pieces declare (in the manner of LAMMPS GRANULAR's sub-models).
 * Adding a piece: its header, and here its #include, its X(SLOT, PIECE)
 * line and the rows of JAM_CONTACT_MODELS it joins.
 *
 * Included twice, without an include guard: by sim_contact.h with FN
 * undefined (the registrations only), and by sim_width.h once per vector
 * width with FN defined (the pieces' code). */

#include "normal_hertz.h"
#include "normal_linear.h"
#include "tangential_mindlin_coulomb.h"
#include "damping_dashpot.h"
#include "rolling_elastic_plastic.h"

#ifndef JAM_CONTACT_PIECES
/* `none` in a slot is a real piece: no keys, no history, no code. */
#define JAM_PIECE_TANGENTIAL_NONE "none", 0, ""
#define JAM_PIECE_DAMPING_NONE "none", 0, ""
#define JAM_PIECE_ROLLING_NONE "none", 0, ""

/* Every piece, X(SLOT, PIECE): the enum JAM_<SLOT>_<PIECE> and the
 * registry's rows (sim_contact.c) are made from it. */
#define JAM_CONTACT_PIECES(X)                    \
    X(NORMAL, HERTZ)                             \
    X(NORMAL, LINEAR)                            \
    X(TANGENTIAL, NONE)                          \
    X(TANGENTIAL, MINDLIN_COULOMB)               \
    X(DAMPING, NONE)                             \
    X(DAMPING, DASHPOT)                          \
    X(ROLLING, NONE)                             \
    X(ROLLING, ELASTIC_PLASTIC)

/* Every combination that has a kernel: X(normal, tangential, damping,
 * rolling), the suffixes of the pieces' enums.  It makes the dispatch table
 * of every vector width (sim_kernels.c); a combination not in it is refused.
 * Rolling resistance rides on a tangential piece (its torques need the spin
 * pass, and a contact that rolls freely but cannot slide has no meaning). */
#define JAM_CONTACT_MODELS(X)                                  \
    X(HERTZ, NONE, NONE, NONE)                                 \
    X(HERTZ, NONE, DASHPOT, NONE)                              \
    X(HERTZ, MINDLIN_COULOMB, NONE, NONE)                      \
    X(HERTZ, MINDLIN_COULOMB, DASHPOT, NONE)                   \
    X(LINEAR, NONE, NONE, NONE)                                \
    X(LINEAR, NONE, DASHPOT, NONE)                             \
    X(LINEAR, MINDLIN_COULOMB, NONE, NONE)                     \
    X(LINEAR, MINDLIN_COULOMB, DASHPOT, NONE)                  \
    X(HERTZ, MINDLIN_COULOMB, NONE, ELASTIC_PLASTIC)           \
    X(HERTZ, MINDLIN_COULOMB, DASHPOT, ELASTIC_PLASTIC)        \
    X(LINEAR, MINDLIN_COULOMB, NONE, ELASTIC_PLASTIC)          \
    X(LINEAR, MINDLIN_COULOMB, DASHPOT, ELASTIC_PLASTIC)
#endif
