#include "mpi_coordinator.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>

#ifdef MORPHODEV_HAVE_MPI
#include <mpi.h>
#endif

namespace morphodev::cli {

namespace {

bool started_by_mpi_launcher() {
  for (const char* variable : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "SLURM_STEP_ID"}) {
    if (std::getenv(variable) != nullptr) return true;
  }
  return false;
}

#ifdef MORPHODEV_HAVE_MPI
class MpiCoordinator final : public RunCoordinator {
 public:
  MpiCoordinator(int* argc, char*** argv) {
    MPI_Init(argc, argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiCoordinator() override { MPI_Finalize(); }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  bool all_ok(bool ok) override {
    int mine = ok ? 1 : 0;
    int all = 0;
    MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    return all == 1;
  }

 private:
  int rank_ = 0;
  int size_ = 1;
};
#endif

RunCoordinator* current = nullptr;

}  // namespace

RunCoordinator* process_coordinator() { return current; }

void set_process_coordinator(RunCoordinator* coordinator) { current = coordinator; }

std::unique_ptr<RunCoordinator> make_mpi_coordinator(int* argc, char*** argv) {
  if (!started_by_mpi_launcher()) return nullptr;
#ifdef MORPHODEV_HAVE_MPI
  return std::make_unique<MpiCoordinator>(argc, argv);
#else
  (void)argc;
  (void)argv;
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  if (size == nullptr) size = std::getenv("PMI_SIZE");
  if (size != nullptr && std::atoi(size) > 1) {
    throw std::runtime_error(
        "started by an MPI launcher with " + std::string(size) +
        " ranks, but this morphodev was built without MPI (configure with "
        "-DMORPHODEV_WITH_MPI=ON)");
  }
  return nullptr;
#endif
}

}  // namespace morphodev::cli
