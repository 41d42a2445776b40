// The shared-memory layout of the <shared_memory> adapter (docs/adapters.md; scripts/rotorsim_shm.py
// reads the same layout). Host byte order (the segment never leaves the machine), every value
// 8-byte aligned.
//
//   header, 64 bytes                        entry i at 64 + 64 i, 64 bytes
//    0 magic     "RSHM" (4 bytes)            0 name       40 bytes, NUL-terminated, NUL-padded
//    4 version   u32 = 1                    40 type       u32: 1 f64, 2 i32, 3 bool
//    8 count     u32 (entries)              44 direction  u32: 1 published (the simulation writes it),
//   12 entrySize u32 = 64                                      2 read (a client writes it)
//   16 seq       u64 (outputs' seqlock)     48 value      8 bytes: f64; i32 in the first 4 bytes;
//   24 frame     u64 (frames completed)                   bool as u32 0 or 1 in the first 4 bytes
//   32 time      f64 (simulated time [s])   56 wseq       u64: a client's write sequence (read entries)
//   40 pid       u32 (the simulation's)
//   44 state     u32: 1 running, 2 finished
//   48 reserved  16 bytes
//
// Published values change only while seq is odd (the simulation adds 1 before and after writing
// them): a reader copies seq, the values, seq again and retries unless both copies are equal and
// even. A client writing a read entry adds 1 to its wseq, writes the value, adds 1 again; the
// simulation takes a value only when wseq is even and equal before and after its copy.
#pragma once
#include <cstddef>
#include <cstdint>

namespace rotorsim::adapters::shm {

constexpr char kMagic[4] = {'R', 'S', 'H', 'M'};
constexpr uint32_t kVersion = 1;
constexpr uint32_t kDirPublished = 1, kDirRead = 2;
constexpr uint32_t kStateRunning = 1, kStateFinished = 2;
constexpr size_t kNameSize = 40;

struct Header {
    char magic[4];
    uint32_t version;
    uint32_t count;
    uint32_t entrySize;
    uint64_t seq;
    uint64_t frame;
    double time;
    uint32_t pid;
    uint32_t state;
    unsigned char reserved[16];
};
struct Entry {
    char name[kNameSize];
    uint32_t type;
    uint32_t direction;
    uint64_t value;  // the 8 value bytes, copied as one aligned word
    uint64_t wseq;
};
static_assert(sizeof(Header) == 64 && sizeof(Entry) == 64, "the documented layout");
static_assert(offsetof(Header, seq) == 16 && offsetof(Header, time) == 32 && offsetof(Header, state) == 44, "header offsets");
static_assert(offsetof(Entry, type) == 40 && offsetof(Entry, value) == 48 && offsetof(Entry, wseq) == 56, "entry offsets");

} // namespace rotorsim::adapters::shm
