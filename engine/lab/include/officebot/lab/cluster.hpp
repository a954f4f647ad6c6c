#pragma once
/// \file The ranks of a run: MPI (OpenMPI) when the program was built with it and started by
/// mpirun, else one rank. Only the thread that made the Cluster calls it (MPI_THREAD_FUNNELED).
#include <optional>
#include <string>

namespace officebot::lab {

class Cluster {
 public:
  /// Initialises MPI when built with it and the environment shows an MPI launcher
  /// (OMPI_COMM_WORLD_SIZE, PMIX_RANK or PMI_SIZE); otherwise a single rank, no MPI calls.
  Cluster();
  ~Cluster();
  Cluster(const Cluster&) = delete;
  Cluster& operator=(const Cluster&) = delete;

  [[nodiscard]] int rank() const { return rank_; }
  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] bool root() const { return rank_ == 0; }
  /// True when this build has MPI at all (whether or not it was started by mpirun).
  [[nodiscard]] static bool built_with_mpi();

  /// The root's `bytes` on every rank (a no-op on one rank).
  void broadcast(std::string& bytes);
  /// To the root, with a tag (blocking until the root can take it).
  void send_to_root(const std::string& bytes, int tag);
  struct Message {
    int source = 0;
    int tag = 0;
    std::string bytes;
  };
  /// The root: the next waiting message, if any (non-blocking).
  [[nodiscard]] std::optional<Message> poll();
  /// Ends every rank (MPI_Abort), e.g. after an error on one of them; exits on one rank.
  [[noreturn]] void abort(int code);

 private:
  int rank_ = 0;
  int size_ = 1;
  // Read only in a build with MPI (clang's -Wunused-private-field sees the other builds).
  [[maybe_unused]] bool mpi_ = false;
};

}  // namespace officebot::lab
