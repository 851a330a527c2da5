#pragma once

/// @file
/// The MPI side of `morphodev run`: when the program was built with MPI and started by
/// mpirun/srun, the runs are shared among the ranks.

#include <memory>

#include "morphodev/experiment/runner.hpp"

namespace morphodev::cli {

/// Initialises MPI when this process was started under an MPI launcher and the program was
/// built with MPI; returns nullptr otherwise (a plain single-process run). MPI is finalised when
/// the returned object is destroyed.
/// @throws std::runtime_error when started by an MPI launcher with several ranks but built
/// without MPI (each rank would otherwise redo and overwrite the same runs).
std::unique_ptr<RunCoordinator> make_mpi_coordinator(int* argc, char*** argv);

/// The coordinator main() created for this process, or nullptr.
RunCoordinator* process_coordinator();

/// Records the coordinator main() created.
void set_process_coordinator(RunCoordinator* coordinator);

}  // namespace morphodev::cli
