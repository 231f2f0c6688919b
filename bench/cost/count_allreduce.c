/* Counts the MPI_Allreduce calls of a process (PMPI interposition, LD_PRELOAD) and prints the
   count of rank 0 at MPI_Finalize: what bench/cost/reductions.sh compares. */
#include <mpi.h>
#include <stdio.h>

static long calls = 0;

int MPI_Allreduce(const void *sendbuf, void *recvbuf, int count, MPI_Datatype datatype, MPI_Op op,
                  MPI_Comm comm)
{
  calls++;
  return PMPI_Allreduce(sendbuf, recvbuf, count, datatype, op, comm);
}

int MPI_Finalize(void)
{
  int me = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &me);
  if (me == 0) fprintf(stderr, "count_allreduce: %ld MPI_Allreduce calls on rank 0\n", calls);
  return PMPI_Finalize();
}
