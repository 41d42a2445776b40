// How a batch's cases are spread: serially, or over the ranks of an MPI job (docs/batch.md). Only
// Parallel.cpp sees mpi.h; a build without MPI (ROTORSIM_HAVE_MPI undefined) always runs serially.
#pragma once
#include "batch/Journal.h"

#include <functional>
#include <string>
#include <vector>

namespace batch {

struct Parallel {
    int rank = 0, size = 1;
    bool mpi = false; ///< MPI was initialised (the batch was started by an MPI launcher)
};

/// Initialises MPI when the build has it and the process was started by an MPI launcher (Open MPI's
/// OMPI_COMM_WORLD_SIZE, a PMI's PMI_SIZE or PMIx's PMIX_RANK in the environment); else serial.
Parallel startParallel();
/// Finalises MPI (when started); every rank returns rank 0's \p code (broadcast).
int stopParallel(const Parallel& p, int code);
/// Whether every rank passes \p ok (a collective: every rank calls it).
bool allRanks(const Parallel& p, bool ok);
/// Ends the whole job at once (MPI_Abort), or the process.
[[noreturn]] void abortParallel(const Parallel& p, const std::string& why);

/// Runs case \p index on this rank.
using RunCase = std::function<Record(int index)>;
/// Rank 0 receives each result as it arrives (on the calling thread), with its case's index.
using CaseDone = std::function<void(int index, const Record& r)>;

/// Rank 0: hands the cases of \p todo out one at a time to whichever rank asks (dynamic load
/// balancing: a rank asks for the next case when it has sent the last one's result), computing cases
/// itself on a second thread, and calls \p done for every result as it arrives. The other ranks run
/// what they are handed until rank 0 tells them to stop (\p todo and \p done are not used there).
/// Waiting is MPI_Iprobe with a 2 ms sleep: no rank spins a core while it waits.
void distribute(const Parallel& p, const std::vector<int>& todo, const RunCase& run, const CaseDone& done);

} // namespace batch
