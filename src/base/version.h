/* version.h — the code version every output names: a hash of the C sources
 * (pipeline/build.mk, CODE_VERSION), compiled into version.c alone. */
#ifndef JAM_VERSION_H
#define JAM_VERSION_H
/* Hash of the C sources this binary was built from ("src-<12 hex>"). */
const char *jam_code_version(void);
#endif
