// mpi_world.hpp — the campaign's view of MPI: which rank of how many, and the few collectives it uses.
//
// MPI is optional at build time (ATTSIM_HAVE_MPI, set by CMake when it finds MPI). At run time MPI is
// started only when the process was launched by an MPI launcher (mpirun, or srun with PMI/PMIx), so
// a plain `attsim campaign` never waits for a runtime it does not need. Without MPI, or when not
// launched by one, the world is one rank and every collective is the identity.
#pragma once

#include <cstdint>
#include <string>

namespace attsim::campaign {

class MpiWorld {
 public:
  /// Starts MPI when built with it and launched by an MPI launcher.
  MpiWorld();
  ~MpiWorld();  //!< finalises MPI when this object started it
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  int rank() const noexcept { return rank_; }
  int size() const noexcept { return size_; }
  bool active() const noexcept { return active_; }  //!< MPI was started

  /// Rank 0's `text` on every rank.
  void broadcast(std::string& text) const;

  /// The sum over ranks.
  std::uint64_t sum(std::uint64_t x) const;

  /// Waits for every rank.
  void barrier() const;

  /// True when this binary was built with MPI.
  static bool built_with_mpi() noexcept;

  /// True when the environment shows an MPI launcher started this process.
  static bool launched_by_mpi() noexcept;

 private:
  int rank_ = 0, size_ = 1;
  bool active_ = false;
};

}  // namespace attsim::campaign
