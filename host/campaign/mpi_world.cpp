// mpi_world.cpp — see mpi_world.hpp.
#include "campaign/mpi_world.hpp"

#include <cstdlib>

#ifdef ATTSIM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1   // the C API only: the deprecated C++ bindings need their own library
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace attsim::campaign {

bool MpiWorld::built_with_mpi() noexcept {
#ifdef ATTSIM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

bool MpiWorld::launched_by_mpi() noexcept {
  // Open MPI's mpirun, PMIx (Open MPI 4+, srun --mpi=pmix) and PMI-1/2 (srun --mpi=pmi2, MPICH).
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

#ifdef ATTSIM_HAVE_MPI

MpiWorld::MpiWorld() {
  if (!launched_by_mpi()) return;
  int started = 0;
  MPI_Initialized(&started);
  if (!started) MPI_Init(nullptr, nullptr);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (active_) MPI_Finalize();
}

void MpiWorld::broadcast(std::string& text) const {
  if (!active_) return;
  unsigned long long n = text.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(n));
  if (n > 0) MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

std::uint64_t MpiWorld::sum(std::uint64_t x) const {
  if (!active_) return x;
  unsigned long long in = x, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return out;
}

void MpiWorld::barrier() const {
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
}

#else

MpiWorld::MpiWorld() = default;
MpiWorld::~MpiWorld() = default;
void MpiWorld::broadcast(std::string&) const {}
std::uint64_t MpiWorld::sum(std::uint64_t x) const { return x; }
void MpiWorld::barrier() const {}

#endif

}  // namespace attsim::campaign
