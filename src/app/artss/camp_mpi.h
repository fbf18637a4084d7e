/* Campaign runs over MPI ranks (artss campaign under mpirun or srun): rank 0 hands out run
 * indices one at a time to whichever worker rank asks next (dynamic assignment, so a long run
 * holds up only its own rank) and writes the reports; every other rank runs what it is given as
 * a child process, exactly as the local pool does. Built only when CMake finds MPI. */
#ifndef ARTSS_CAMP_MPI_H
#define ARTSS_CAMP_MPI_H

#include <stdbool.h>

#include "camp/camp_pool.h"

/* Whether this process was started by an MPI launcher with more than one rank. */
bool camp_mpi_launched(void);
/* Runs the N runs TODO[] over the ranks. On rank 0 returns 0 (or 2 on an MPI error) and sets
 * *is_root; on the others returns what the process should exit with. MPI is finalised on return. */
int camp_mpi_run(const struct camp_exec *e, const long *todo, long n, struct camp_progress *pg,
                 bool *is_root);

#endif
