#include "batch/Parallel.h"

#ifdef ROTORSIM_HAVE_MPI
#include <mpi.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <iostream>
#include <mutex>
#include <thread>

namespace batch {

namespace {

/// The next case to hand out (shared by rank 0's server and its own computing thread).
class Dispenser {
public:
    explicit Dispenser(const std::vector<int>& todo) : m_todo(todo) {}
    int next() {
        std::lock_guard<std::mutex> l(m_m);
        return m_next < m_todo.size() ? m_todo[m_next++] : -1;
    }

private:
    std::mutex m_m;
    const std::vector<int>& m_todo;
    size_t m_next = 0;
};

#ifdef ROTORSIM_HAVE_MPI
bool launchedByMpi() {
    for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK"})
        if (std::getenv(v)) return true;
    return false;
}

constexpr int kTagResult = 1; ///< worker -> 0: "INDEX\nRECORD" (empty: the first request)
constexpr int kTagWork = 2;   ///< 0 -> worker: a case index, -1 = stop
constexpr int kTagExit = 3;   ///< 0 -> worker: the exit code, when rank 0 has written the results
constexpr auto kPollSleep = std::chrono::milliseconds(2);

/// Waits for a message with \p tag from \p source without spinning; returns its status.
MPI_Status waitFor(int source, int tag) {
    for (;;) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, &st);
        if (flag) return st;
        std::this_thread::sleep_for(kPollSleep);
    }
}

void workerLoop(const RunCase& run) {
    std::string msg;
    for (;;) {
        MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD);
        waitFor(0, kTagWork);
        int index = -1;
        MPI_Recv(&index, 1, MPI_INT, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        if (index < 0) return;
        msg = std::to_string(index) + "\n" + encodeRecord(run(index));
    }
}

/// One worker's message on rank 0: the result it carries (if any) to \p done, the next case back.
/// Returns false when that worker was told to stop.
bool serveOne(const MPI_Status& st, Dispenser& d, const CaseDone& done) {
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string buf(static_cast<size_t>(n), '\0');
    MPI_Recv(buf.data(), n, MPI_CHAR, st.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (n > 0) {
        const size_t nl = buf.find('\n');
        Record r;
        if (nl == std::string::npos || !decodeRecord(buf.substr(nl + 1), r)) throw std::runtime_error("a malformed result from rank " + std::to_string(st.MPI_SOURCE));
        done(std::stoi(buf.substr(0, nl)), r);
    }
    int next = d.next();
    MPI_Send(&next, 1, MPI_INT, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD);
    return next >= 0;
}

void serverLoop(const Parallel& p, const std::vector<int>& todo, const RunCase& run, const CaseDone& done) {
    Dispenser d(todo);
    std::mutex m;
    std::deque<std::pair<int, Record>> local;
    bool localFinished = false;
    std::thread own([&] { // rank 0 computes cases too
        try {
            for (int i = d.next(); i >= 0; i = d.next()) {
                Record r = run(i);
                std::lock_guard<std::mutex> l(m);
                local.emplace_back(i, std::move(r));
            }
        } catch (const std::exception& e) {
            abortParallel(p, std::string("rank 0: ") + e.what());
        }
        std::lock_guard<std::mutex> l(m);
        localFinished = true;
    });
    int active = p.size - 1;
    for (bool finished = false; !finished;) {
        bool idle = true;
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
            idle = false;
            if (!serveOne(st, d, done)) --active;
        }
        std::deque<std::pair<int, Record>> mine;
        {
            std::lock_guard<std::mutex> l(m);
            mine.swap(local);
            finished = localFinished && active == 0;
        }
        for (const auto& [i, r] : mine) done(i, r);
        if (idle && mine.empty() && !finished) std::this_thread::sleep_for(kPollSleep);
    }
    own.join();
}
#endif

} // namespace

Parallel startParallel() {
    Parallel p;
#ifdef ROTORSIM_HAVE_MPI
    if (!launchedByMpi()) return p;
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided); // only the main thread calls MPI
    MPI_Comm_rank(MPI_COMM_WORLD, &p.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &p.size);
    p.mpi = true;
#endif
    return p;
}

int stopParallel(const Parallel& p, int code) {
#ifdef ROTORSIM_HAVE_MPI
    if (p.mpi) { // point to point, not MPI_Bcast: a worker may wait long for rank 0's last case, and must not spin
        if (p.rank == 0)
            for (int r = 1; r < p.size; ++r) MPI_Send(&code, 1, MPI_INT, r, kTagExit, MPI_COMM_WORLD);
        else {
            waitFor(0, kTagExit);
            MPI_Recv(&code, 1, MPI_INT, 0, kTagExit, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        }
        MPI_Finalize();
    }
#endif
    return code;
}

bool allRanks(const Parallel& p, bool ok) {
    int mine = ok ? 1 : 0, all = mine;
#ifdef ROTORSIM_HAVE_MPI
    if (p.mpi) MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
#endif
    return all == 1;
}

void abortParallel(const Parallel& p, const std::string& why) {
    std::cerr << "rotorsim: error: batch rank " << p.rank << ": " << why << "\n";
#ifdef ROTORSIM_HAVE_MPI
    if (p.mpi) MPI_Abort(MPI_COMM_WORLD, 2);
#endif
    std::exit(2);
}

void distribute(const Parallel& p, const std::vector<int>& todo, const RunCase& run, const CaseDone& done) {
#ifdef ROTORSIM_HAVE_MPI
    if (p.mpi && p.size > 1) {
        if (p.rank == 0) serverLoop(p, todo, run, done);
        else workerLoop(run);
        return;
    }
#endif
    (void)p;
    for (int i : todo) done(i, run(i));
}

} // namespace batch
