#include "officebot/lab/cluster.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef OFFICEBOT_HAVE_MPI
#include <mpi.h>
#endif

namespace officebot::lab {

bool Cluster::built_with_mpi() {
#ifdef OFFICEBOT_HAVE_MPI
  return true;
#else
  return false;
#endif
}

Cluster::Cluster() {
#ifndef OFFICEBOT_HAVE_MPI
  // Started by mpirun with several ranks but built without MPI: every rank would run every trial
  // into the same folder. Refuse instead.
  for (const char* var : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    if (const char* n = std::getenv(var); n != nullptr && std::atoi(n) > 1) {
      throw std::runtime_error("started by mpirun with " + std::string(n) +
                               " ranks, but this officebot was built without MPI (install libopenmpi-dev and rebuild)");
    }
  }
#endif
#ifdef OFFICEBOT_HAVE_MPI
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
                        std::getenv("PMI_SIZE") != nullptr;
  if (!launched) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  mpi_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

Cluster::~Cluster() {
#ifdef OFFICEBOT_HAVE_MPI
  if (mpi_) MPI_Finalize();
#endif
}

void Cluster::broadcast(std::string& bytes) {
#ifdef OFFICEBOT_HAVE_MPI
  if (size_ < 2) return;
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
#else
  (void)bytes;
#endif
}

void Cluster::send_to_root(const std::string& bytes, int tag) {
#ifdef OFFICEBOT_HAVE_MPI
  if (size_ < 2) return;
  if (bytes.size() > 0x7fffffffULL) throw std::runtime_error("an MPI message over 2 GiB");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, 0, tag, MPI_COMM_WORLD);
#else
  (void)bytes;
  (void)tag;
#endif
}

std::optional<Cluster::Message> Cluster::poll() {
#ifdef OFFICEBOT_HAVE_MPI
  if (size_ < 2) return std::nullopt;
  int flag = 0;
  MPI_Status status;
  MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
  if (flag == 0) return std::nullopt;
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  Message m{status.MPI_SOURCE, status.MPI_TAG, std::string(static_cast<std::size_t>(count), '\0')};
  MPI_Recv(m.bytes.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return m;
#else
  return std::nullopt;
#endif
}

void Cluster::abort(int code) {
#ifdef OFFICEBOT_HAVE_MPI
  if (mpi_) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace officebot::lab
