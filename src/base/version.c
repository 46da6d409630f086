/* version.c — the code version compiled into every tool (a source hash). */
#include "version.h"

#ifndef JAM_CODE_VERSION
#define JAM_CODE_VERSION "unknown"
#endif

const char *jam_code_version(void) { return JAM_CODE_VERSION; }
