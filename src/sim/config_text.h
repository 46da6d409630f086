/* config_text.h — plain-text configurations made elsewhere: one line
 * "x y radius" per grain, '#' header lines of which one gives the box as
 * "L = <value>" (the format of tests/bench/states/conf_N*.txt), and an
 * optional velocity file with "vx vy" lines. */
#ifndef JAM_CONFIG_TEXT_H
#define JAM_CONFIG_TEXT_H

#include "packing.h"

/* vel_path may be NULL (velocities zero). */
jam_status jam_config_text_read(const char *path, const char *vel_path, jam_packing *pk);

#endif
