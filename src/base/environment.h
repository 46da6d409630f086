/* environment.h — what a run's bytes depend on besides its sources: the
 * compiler that built the tool, the HDF5, GSL and glibc it runs with, and
 * the CPU.  jam_simulate names them in the first record of its run in the
 * event log (the "start" event), so a packing made on another machine (a
 * SLURM node) says where it came from; pipeline/environment.sh gives the
 * same for the scripts' records and PROVENANCE files. */
#ifndef JAM_ENVIRONMENT_H
#define JAM_ENVIRONMENT_H

#include <stddef.h>

/* "gcc 12.2.0" or "clang 14.0.6": the compiler of this binary. */
const char *jam_env_compiler(void);
/* Versions of the libraries this process runs with ("1.10.8"); asking
 * does not start HDF5. */
void jam_env_hdf5(char *buf, size_t size);
const char *jam_env_gsl(void);
const char *jam_env_glibc(void);
/* The CPU's model name (/proc/cpuinfo), "unknown" where it says none. */
void jam_env_cpu(char *buf, size_t size);

#endif
