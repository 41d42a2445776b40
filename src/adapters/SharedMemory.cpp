// The shared-memory connector (docs/adapters.md, layout in SharedMemoryLayout.h): publishes
// properties after every host frame and applies the values clients write before the next one.
#include "adapters/AdapterDescs.h"
#include "adapters/Adapters.h"
#include "adapters/SharedMemoryLayout.h"

#include "rotorsim/Error.h"
#include "rotorsim/Simulation.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cmath>
#include <cstring>
#include <iostream>
#include <memory>
#include <set>

namespace rotorsim::adapters {

namespace {

uint64_t load(const uint64_t* p) { return __atomic_load_n(p, __ATOMIC_ACQUIRE); }
void store(uint64_t* p, uint64_t v) { __atomic_store_n(p, v, __ATOMIC_RELEASE); }

uint64_t encode(ShmType t, double v) {
    uint64_t w = 0;
    if (t == ShmType::F64) {
        std::memcpy(&w, &v, 8);
    } else if (t == ShmType::I32) { // rounded, clamped to the int32 range; a non-finite value as 0
        const double c = std::isfinite(v) ? std::fmax(INT32_MIN, std::fmin(INT32_MAX, v)) : 0.0;
        const int32_t i = static_cast<int32_t>(std::lround(c));
        std::memcpy(&w, &i, 4);
    } else {
        const uint32_t b = v != 0 ? 1u : 0u;
        std::memcpy(&w, &b, 4);
    }
    return w;
}

/// The value a client wrote; false when it is not one of the type's values (a bool other than 0, 1).
bool decode(ShmType t, uint64_t w, double& v) {
    if (t == ShmType::F64) {
        std::memcpy(&v, &w, 8);
        return std::isfinite(v);
    }
    if (t == ShmType::I32) {
        int32_t i;
        std::memcpy(&i, &w, 4);
        v = i;
        return true;
    }
    uint32_t b;
    std::memcpy(&b, &w, 4);
    v = b;
    return b <= 1;
}

struct Variable {
    ShmVariableDesc d;
    Simulation::PropertyHandle handle;
    uint64_t lastTaken = 0; // the value bits last applied (or initially written)
    uint64_t lastRejected = 0;
    bool rejected = false;
};

class SharedMemoryConnector : public Adapter {
public:
    SharedMemoryConnector(const SharedMemoryDesc& d, Simulation& sim) : m_d(d) {
        for (const auto& v : d.variables) m_vars.push_back({v, checkVariable(v, sim)});
    }
    ~SharedMemoryConnector() override { close(); }
    void start(Simulation& sim) override;
    void beforeFrame(Simulation& sim) override;
    void afterFrame(Simulation& sim) override {
        ++m_frame;
        publish(sim);
    }
    void finish(Simulation& sim) override {
        if (!m_map) return;
        publish(sim);
        header()->state = shm::kStateFinished;
        close();
    }

private:
    Simulation::PropertyHandle checkVariable(const ShmVariableDesc& v, Simulation& sim) const;
    shm::Header* header() const { return static_cast<shm::Header*>(m_map); }
    shm::Entry* entry(size_t i) const { return reinterpret_cast<shm::Entry*>(static_cast<char*>(m_map) + 64 + 64 * i); }
    void publish(Simulation& sim);
    void take(Variable& v, size_t i, Simulation& sim);
    void close();
    SharedMemoryDesc m_d;
    std::vector<Variable> m_vars;
    void* m_map = nullptr;
    size_t m_size = 0;
    uint64_t m_frame = 0;
};

Simulation::PropertyHandle SharedMemoryConnector::checkVariable(const ShmVariableDesc& v, Simulation& sim) const {
    const char* el = v.input ? "read" : "publish";
    auto fail = [&](const std::string& why) { throw ModelError(m_d.sourceFile, v.line, el, v.variable + ": " + why); };
    if (!sim.hasProperty(v.property)) fail("unknown property '" + v.property + "' (rotorsim props MODEL lists them)");
    const PropertyInfo& p = sim.getPropertyInfo(v.property);
    if (v.input && p.access != PropertyAccess::ReadWrite)
        fail("property '" + v.property + "' is read-only: only inputs and parameters can be read from shared memory");
    if (v.input && v.type == ShmType::Bool && !(p.min >= 0 && p.max <= 1))
        fail("type bool needs a switch (a property ranging within 0 .. 1); '" + v.property + "' is not one");
    return sim.findProperty(v.property);
}

void SharedMemoryConnector::start(Simulation& sim) {
    const int fd = shm_open(m_d.segment.c_str(), O_CREAT | O_RDWR, 0600);
    if (fd < 0)
        throw ModelError(m_d.sourceFile, m_d.sourceLine, "shared_memory", "cannot open '" + m_d.segment + "': " + std::strerror(errno));
    m_size = 64 + 64 * m_vars.size();
    void* map = ftruncate(fd, static_cast<off_t>(m_size)) == 0 ? mmap(nullptr, m_size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0) : MAP_FAILED;
    const int err = errno;
    ::close(fd);
    if (map == MAP_FAILED)
        throw ModelError(m_d.sourceFile, m_d.sourceLine, "shared_memory", "cannot map '" + m_d.segment + "': " + std::strerror(err));
    m_map = map;
    std::memset(m_map, 0, m_size);
    auto* h = header();
    h->version = shm::kVersion;
    h->count = static_cast<uint32_t>(m_vars.size());
    h->entrySize = sizeof(shm::Entry);
    h->pid = static_cast<uint32_t>(getpid());
    h->state = shm::kStateRunning;
    for (size_t i = 0; i < m_vars.size(); ++i) {
        auto& v = m_vars[i];
        auto* e = entry(i);
        std::strncpy(e->name, v.d.variable.c_str(), shm::kNameSize - 1);
        e->type = static_cast<uint32_t>(v.d.type);
        e->direction = v.d.input ? shm::kDirRead : shm::kDirPublished;
        v.lastTaken = encode(v.d.type, sim.getProperty(v.handle));
        store(&e->value, v.lastTaken);
    }
    publish(sim);
    // the magic last: a client that sees it sees the whole layout
    __atomic_thread_fence(__ATOMIC_RELEASE);
    std::memcpy(h->magic, shm::kMagic, 4);
}

void SharedMemoryConnector::take(Variable& v, size_t i, Simulation& sim) {
    auto* e = entry(i);
    const uint64_t s0 = load(&e->wseq);
    const uint64_t w = load(&e->value);
    const uint64_t s1 = load(&e->wseq);
    if ((s0 & 1) || s0 != s1 || w == v.lastTaken) return; // being written (next frame) or unchanged
    if (v.rejected && w == v.lastRejected) return;        // reported once already
    double x = 0;
    std::string why;
    if (!decode(v.d.type, w, x)) why = std::string("not a ") + toString(v.d.type) + " value";
    else try {
            sim.setProperty(v.handle, x);
        } catch (const UsageError& err) {
            why = err.what();
        }
    if (why.empty()) {
        v.lastTaken = w;
        v.rejected = false;
        return;
    }
    std::cerr << "rotorsim: shared memory " << m_d.segment << ": " << v.d.variable << " refused: " << why << "\n";
    v.rejected = true;
    v.lastRejected = w;
}

void SharedMemoryConnector::beforeFrame(Simulation& sim) {
    for (size_t i = 0; i < m_vars.size(); ++i)
        if (m_vars[i].d.input) take(m_vars[i], i, sim);
}

void SharedMemoryConnector::publish(Simulation& sim) {
    auto* h = header();
    const uint64_t seq = load(&h->seq);
    store(&h->seq, seq + 1);
    for (size_t i = 0; i < m_vars.size(); ++i)
        if (!m_vars[i].d.input) store(&entry(i)->value, encode(m_vars[i].d.type, sim.getProperty(m_vars[i].handle)));
    store(&h->frame, m_frame);
    double t = sim.getTime();
    uint64_t tw;
    std::memcpy(&tw, &t, 8);
    store(reinterpret_cast<uint64_t*>(&h->time), tw);
    store(&h->seq, seq + 2);
}

void SharedMemoryConnector::close() {
    if (!m_map) return;
    munmap(m_map, m_size);
    m_map = nullptr;
    if (!m_d.keep) shm_unlink(m_d.segment.c_str());
}

} // namespace

std::unique_ptr<Adapter> makeSharedMemoryConnector(const SharedMemoryDesc& d, Simulation& sim) {
    return std::make_unique<SharedMemoryConnector>(d, sim);
}

} // namespace rotorsim::adapters
