/* packing_content.h — the physical content of a packing as canonical text:
 * every field of jam_packing except its parameters and provenance (meta), in
 * a fixed order, each double as a C99 hex float (exact, and the same text on
 * every machine).  Two packings have the same content text exactly when the
 * simulation produced the same grains, contacts, forces and observables,
 * whichever code version or kernel name their files carry; results/<scene>/
 * publishes the sha256 of this text for every packing (pipeline/results.mk). */
#ifndef JAM_PACKING_CONTENT_H
#define JAM_PACKING_CONTENT_H

#include <stdio.h>

#include "packing.h"
#include "status.h"

#define JAM_PACKING_CONTENT_VERSION 1

/* Write the content text of pk to out; JAM_ERR_IO if the stream fails. */
jam_status jam_packing_content_write(FILE *out, const jam_packing *pk);

#endif
