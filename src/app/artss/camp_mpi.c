/* MPI distribution of campaign runs (camp_mpi.h). The results directory must be one every rank
 * sees (a shared file system on a cluster): each run's child writes its result file there. */
#include "camp_mpi.h"

#include <mpi.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <time.h>

enum { TAG_ASK = 1, TAG_RUN = 2 };

bool camp_mpi_launched(void)
{
    /* Open MPI's mpirun, and PMI/PMIx launchers (srun) set these in every rank's environment. */
    const char *vars[] = {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"};
    for (size_t i = 0; i < sizeof(vars) / sizeof(vars[0]); i++) {
        const char *v = getenv(vars[i]);
        if (v != NULL && atoi(v) > 1)
            return true;
    }
    return false;
}

/* Runs one run in a child and waits for it within the time budget; its status. */
static int run_child(const struct camp_exec *e, long index)
{
    char err[600];
    pid_t pid = camp_spawn(e, index, err, sizeof(err));
    if (pid < 0) {
        fprintf(stderr, "artss campaign: %s\n", err);
        return camp_settle(e, index, 255 << 8, false);
    }
    double t0 = camp_now_s();
    bool killed = false;
    int status = 0;
    for (;;) {
        pid_t r = waitpid(pid, &status, WNOHANG);
        if (r == pid)
            break;
        camp_poll_signal(e);
        if (!killed && (camp_now_s() - t0 > e->c->timeout_s || *e->interrupted != 0)) {
            kill(pid, SIGKILL);
            killed = true;
        }
        struct timespec ts = {0, 2000000};
        nanosleep(&ts, NULL);
    }
    if (*e->interrupted != 0)
        return -1;
    return camp_settle(e, index, status, killed);
}

static int root(const struct camp_exec *e, const long *todo, long n, int size,
                struct camp_progress *pg)
{
    long next = 0;
    int active = size - 1;
    while (active > 0) {
        /* A request carries the worker's last run and its status (index -1: its first ask). */
        int64_t msg[2];
        MPI_Status st;
        if (MPI_Recv(msg, 2, MPI_INT64_T, MPI_ANY_SOURCE, TAG_ASK, MPI_COMM_WORLD, &st) !=
            MPI_SUCCESS)
            return 2;
        if (msg[0] >= 0 && msg[1] >= 0) {
            struct camp_run r;
            camp_run_at(e->c, (long)msg[0], &r);
            camp_progress_run(pg, r.id, (int)msg[1]);
        }
        camp_poll_signal(e);
        int64_t give = *e->interrupted == 0 && next < n ? (int64_t)todo[next++] : -1;
        if (give < 0)
            active--;
        MPI_Send(&give, 1, MPI_INT64_T, st.MPI_SOURCE, TAG_RUN, MPI_COMM_WORLD);
    }
    camp_progress_end(pg);
    return *e->interrupted != 0 ? 128 + (int)*e->interrupted : 0;
}

static int worker(const struct camp_exec *e)
{
    int64_t msg[2] = {-1, -1};
    for (;;) {
        MPI_Send(msg, 2, MPI_INT64_T, 0, TAG_ASK, MPI_COMM_WORLD);
        int64_t index;
        MPI_Recv(&index, 1, MPI_INT64_T, 0, TAG_RUN, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (index < 0)
            return 0;
        msg[0] = index;
        msg[1] = run_child(e, (long)index);
    }
}

int camp_mpi_run(const struct camp_exec *e, const long *todo, long n, struct camp_progress *pg,
                 bool *is_root)
{
    int rank = 0, size = 1;
    if (MPI_Init(NULL, NULL) != MPI_SUCCESS) {
        fprintf(stderr, "artss campaign: MPI_Init failed\n");
        *is_root = true;
        return 2;
    }
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    *is_root = rank == 0;
    int rc;
    if (size < 2) {
        rc = camp_pool_run(e, todo, n, 1, pg);
    } else if (rank == 0) {
        fprintf(stderr, "artss campaign: %ld runs over %d MPI worker ranks\n", n, size - 1);
        rc = root(e, todo, n, size, pg);
    } else {
        rc = worker(e);
    }
    MPI_Finalize();
    return rc;
}
