# EpiCell2D for LAMMPS. Copyright (2026) the EpiCell2D developers.
# Distributed under the GNU General Public License, version 2 (see LICENSE).
"""Bytes each MPI rank sends, measured with a small PMPI interposer (helper of scale.py).

Debian has no MPI profiling tool without the network (no mpiP package), so this module
carries its own: a C library of wrappers (MPI_Send -> PMPI_Send, ...) built with mpicc into
a cache folder and loaded into LAMMPS with LD_PRELOAD (`mpirun -x LD_PRELOAD=...`). It
counts, per rank, the point-to-point messages and bytes sent (Send, Isend, Rsend, Ssend,
Sendrecv, ...) and the payload bytes each rank hands to collectives (Allreduce, Bcast,
Alltoall(v), Allgather(v), Reduce, Scan, ...), and writes a snapshot of the counters with
the wall clock at every MPI_Barrier and at MPI_Finalize to $MPIBYTES_PREFIX.<rank>.

LAMMPS's `run` puts one barrier right before the time-step loop and one right after it
(Timer::barrier_start/stop) and none inside it, so the counts between those two snapshots
are those of the loop alone: `loop_counts()` takes the interval between consecutive
barriers whose length matches the loop time LAMMPS printed.
"""
import hashlib
import subprocess
from pathlib import Path

SOURCE = r"""
#include <mpi.h>
#include <stdio.h>
#include <stdlib.h>

static long long p2p_bytes = 0, p2p_msgs = 0, coll_bytes = 0, coll_calls = 0;
static FILE *out = NULL;

static long long nbytes(int count, MPI_Datatype t)
{
  int size = 0;
  if (t == MPI_DATATYPE_NULL) return 0;
  PMPI_Type_size(t, &size);
  return (long long) count * size;
}

static void snapshot(const char *what)
{
  if (!out) {
    const char *prefix = getenv("MPIBYTES_PREFIX");
    int rank = 0;
    char path[4096];
    if (!prefix) return;
    PMPI_Comm_rank(MPI_COMM_WORLD, &rank);
    snprintf(path, sizeof(path), "%s.%d", prefix, rank);
    out = fopen(path, "w");
    if (!out) return;
  }
  fprintf(out, "%s %.9f %lld %lld %lld %lld\n", what, PMPI_Wtime(), p2p_bytes, p2p_msgs,
          coll_bytes, coll_calls);
  fflush(out);
}

#define P2P(count, type) do { p2p_bytes += nbytes(count, type); p2p_msgs++; } while (0)
#define COLL(bytes) do { coll_bytes += (bytes); coll_calls++; } while (0)

int MPI_Send(const void *b, int c, MPI_Datatype t, int d, int tag, MPI_Comm m)
{ P2P(c, t); return PMPI_Send(b, c, t, d, tag, m); }
int MPI_Rsend(const void *b, int c, MPI_Datatype t, int d, int tag, MPI_Comm m)
{ P2P(c, t); return PMPI_Rsend(b, c, t, d, tag, m); }
int MPI_Ssend(const void *b, int c, MPI_Datatype t, int d, int tag, MPI_Comm m)
{ P2P(c, t); return PMPI_Ssend(b, c, t, d, tag, m); }
int MPI_Bsend(const void *b, int c, MPI_Datatype t, int d, int tag, MPI_Comm m)
{ P2P(c, t); return PMPI_Bsend(b, c, t, d, tag, m); }
int MPI_Isend(const void *b, int c, MPI_Datatype t, int d, int tag, MPI_Comm m, MPI_Request *r)
{ P2P(c, t); return PMPI_Isend(b, c, t, d, tag, m, r); }
int MPI_Irsend(const void *b, int c, MPI_Datatype t, int d, int tag, MPI_Comm m, MPI_Request *r)
{ P2P(c, t); return PMPI_Irsend(b, c, t, d, tag, m, r); }
int MPI_Issend(const void *b, int c, MPI_Datatype t, int d, int tag, MPI_Comm m, MPI_Request *r)
{ P2P(c, t); return PMPI_Issend(b, c, t, d, tag, m, r); }
int MPI_Sendrecv(const void *sb, int sc, MPI_Datatype st, int d, int stag, void *rb, int rc,
                 MPI_Datatype rt, int s, int rtag, MPI_Comm m, MPI_Status *status)
{ P2P(sc, st); return PMPI_Sendrecv(sb, sc, st, d, stag, rb, rc, rt, s, rtag, m, status); }
int MPI_Sendrecv_replace(void *b, int c, MPI_Datatype t, int d, int stag, int s, int rtag,
                         MPI_Comm m, MPI_Status *status)
{ P2P(c, t); return PMPI_Sendrecv_replace(b, c, t, d, stag, s, rtag, m, status); }

int MPI_Allreduce(const void *sb, void *rb, int c, MPI_Datatype t, MPI_Op op, MPI_Comm m)
{ COLL(nbytes(c, t)); return PMPI_Allreduce(sb, rb, c, t, op, m); }
int MPI_Reduce(const void *sb, void *rb, int c, MPI_Datatype t, MPI_Op op, int root, MPI_Comm m)
{ COLL(nbytes(c, t)); return PMPI_Reduce(sb, rb, c, t, op, root, m); }
int MPI_Scan(const void *sb, void *rb, int c, MPI_Datatype t, MPI_Op op, MPI_Comm m)
{ COLL(nbytes(c, t)); return PMPI_Scan(sb, rb, c, t, op, m); }
int MPI_Exscan(const void *sb, void *rb, int c, MPI_Datatype t, MPI_Op op, MPI_Comm m)
{ COLL(nbytes(c, t)); return PMPI_Exscan(sb, rb, c, t, op, m); }
int MPI_Bcast(void *b, int c, MPI_Datatype t, int root, MPI_Comm m)
{ COLL(nbytes(c, t)); return PMPI_Bcast(b, c, t, root, m); }
int MPI_Allgather(const void *sb, int sc, MPI_Datatype st, void *rb, int rc, MPI_Datatype rt,
                  MPI_Comm m)
{ COLL(nbytes(sc, st)); return PMPI_Allgather(sb, sc, st, rb, rc, rt, m); }
int MPI_Allgatherv(const void *sb, int sc, MPI_Datatype st, void *rb, const int *rc,
                   const int *displs, MPI_Datatype rt, MPI_Comm m)
{ COLL(nbytes(sc, st)); return PMPI_Allgatherv(sb, sc, st, rb, rc, displs, rt, m); }
int MPI_Gather(const void *sb, int sc, MPI_Datatype st, void *rb, int rc, MPI_Datatype rt,
               int root, MPI_Comm m)
{ COLL(nbytes(sc, st)); return PMPI_Gather(sb, sc, st, rb, rc, rt, root, m); }
int MPI_Gatherv(const void *sb, int sc, MPI_Datatype st, void *rb, const int *rc,
                const int *displs, MPI_Datatype rt, int root, MPI_Comm m)
{ COLL(nbytes(sc, st)); return PMPI_Gatherv(sb, sc, st, rb, rc, displs, rt, root, m); }
int MPI_Alltoall(const void *sb, int sc, MPI_Datatype st, void *rb, int rc, MPI_Datatype rt,
                 MPI_Comm m)
{
  int n = 1;
  PMPI_Comm_size(m, &n);
  COLL(nbytes(sc, st) * n);
  return PMPI_Alltoall(sb, sc, st, rb, rc, rt, m);
}
int MPI_Alltoallv(const void *sb, const int *sc, const int *sd, MPI_Datatype st, void *rb,
                  const int *rc, const int *rd, MPI_Datatype rt, MPI_Comm m)
{
  int n = 1, k;
  long long sum = 0;
  PMPI_Comm_size(m, &n);
  for (k = 0; k < n; k++) sum += sc[k];
  COLL(nbytes(1, st) * sum);
  return PMPI_Alltoallv(sb, sc, sd, st, rb, rc, rd, rt, m);
}

int MPI_Barrier(MPI_Comm m)
{
  int rc = PMPI_Barrier(m);
  (void) m;
  snapshot("barrier");
  return rc;
}

int MPI_Finalize(void)
{
  snapshot("finalize");
  if (out) fclose(out);
  out = NULL;
  return PMPI_Finalize();
}
"""


def build(cache_dir):
    """Compile the interposer (once per source text) into cache_dir; returns the .so path."""
    cache_dir = Path(cache_dir)
    cache_dir.mkdir(parents=True, exist_ok=True)
    tag = hashlib.sha256(SOURCE.encode()).hexdigest()[:12]
    lib = cache_dir / f"libmpibytes-{tag}.so"
    if not lib.exists():
        src = cache_dir / f"mpibytes-{tag}.c"
        src.write_text(SOURCE)
        subprocess.run(["mpicc", "-O2", "-shared", "-fPIC", "-o", str(lib), str(src)], check=True)
    return lib


def read(prefix, ranks):
    """Per rank, the list of snapshots (what, wall, p2p_bytes, p2p_msgs, coll_bytes, coll_calls)."""
    out = []
    for r in range(ranks):
        rows = []
        for line in Path(f"{prefix}.{r}").read_text().split("\n"):
            w = line.split()
            if len(w) == 6:
                rows.append((w[0], float(w[1]), *map(int, w[2:])))
        out.append(rows)
    return out


def loop_counts(prefix, ranks, loop_seconds, tolerance=0.1, spans=False):
    """Per rank, the counts of a run's time-step loop: the interval between two consecutive
    barriers whose length is closest to the loop time LAMMPS printed (LAMMPS also puts
    barriers after the loop, at its clean-up). Returns a list of dicts (p2p_bytes, p2p_msgs,
    coll_bytes, coll_calls, seconds); raises when no interval is within tolerance. With
    spans, the interval may span barriers inside the loop (the closest span of any two)."""
    result = []
    for rows in read(prefix, ranks):
        barriers = [r for r in rows if r[0] == "barrier"]
        if len(barriers) < 2:
            raise RuntimeError(f"mpi_bytes: {prefix}: fewer than two barriers recorded")
        # spans: any two barriers, for a loop with barriers of its own (a division's)
        pairs = [(a, b) for k, a in enumerate(barriers) for b in barriers[k + 1:]] if spans \
            else list(zip(barriers[:-1], barriers[1:]))
        a, b = min(pairs, key=lambda ab: abs(ab[1][1] - ab[0][1] - loop_seconds))
        seconds = b[1] - a[1]
        if abs(seconds - loop_seconds) > tolerance * loop_seconds + 0.02:
            raise RuntimeError(f"mpi_bytes: no barrier interval lasts the loop's {loop_seconds:.3f} s "
                               f"(closest {seconds:.3f} s)")
        result.append({"p2p_bytes": b[2] - a[2], "p2p_msgs": b[3] - a[3],
                       "coll_bytes": b[4] - a[4], "coll_calls": b[5] - a[5], "seconds": seconds})
    return result
