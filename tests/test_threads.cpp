// Several Simulations live in one process (README, "As a library"): two of them flown in two
// std::threads give, bit for bit, the results of flying them one after the other. The reference is
// the same computation done another way (sequentially, in this thread), not a stored output. Built
// with ThreadSanitizer in CI (docs/reliability.md), this is also the data-race check of the library:
// each thread reads its model file, builds the multibody system and steps it, so the model reader,
// the component registry and the solver are all exercised from two threads at once.
#include "TestUtil.h"
#include "rotorsim/Model.h"
#include "rotorsim/Simulation.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <thread>
#include <vector>

namespace {

/// Every step's state vector and channels, concatenated.
struct Record {
    std::vector<double> values;
    std::string error;
};

/// Fly \p model for \p steps with the collective lever at \p collective; record every step.
Record fly(const std::string& model, double collective, int steps) {
    Record r;
    try {
        rotorsim::Simulation sim(rotorsim::loadModel(rt::sourcePath(model)));
        if (sim.hasProperty("fcs/collective")) sim.setProperty("fcs/collective", collective);
        for (int k = 0; k < steps; ++k) {
            sim.step();
            const auto y = sim.getStateVector();
            const auto c = sim.getChannels();
            r.values.insert(r.values.end(), y.begin(), y.end());
            r.values.insert(r.values.end(), c.begin(), c.end());
        }
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    return r;
}

bool bitwiseEqual(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

void expectThreadedEqualsSequential(const std::string& modelA, const std::string& modelB, int steps) {
    // one after the other, in this thread
    const Record seqA = fly(modelA, 0.55, steps);
    const Record seqB = fly(modelB, 0.45, steps);
    ASSERT_TRUE(seqA.error.empty()) << seqA.error;
    ASSERT_TRUE(seqB.error.empty()) << seqB.error;
    ASSERT_FALSE(seqA.values.empty());
    // both at once
    Record parA, parB;
    std::thread ta([&] { parA = fly(modelA, 0.55, steps); });
    std::thread tb([&] { parB = fly(modelB, 0.45, steps); });
    ta.join();
    tb.join();
    ASSERT_TRUE(parA.error.empty()) << parA.error;
    ASSERT_TRUE(parB.error.empty()) << parB.error;
    EXPECT_TRUE(bitwiseEqual(seqA.values, parA.values)) << modelA << ": the threaded run differs from the sequential one";
    EXPECT_TRUE(bitwiseEqual(seqB.values, parB.values)) << modelB << ": the threaded run differs from the sequential one";
    // the two inputs differ, so the two records must too: the comparison above can fail
    if (modelA == modelB) EXPECT_FALSE(bitwiseEqual(seqA.values, seqB.values)) << "the two runs were meant to differ";
}

} // namespace

// The same aircraft twice (shared read-only model data, a table read by both), different collective.
TEST(Threads, TwoSimulationsOfOneModelMatchSequentialBitForBit) {
    expectThreadedEqualsSequential("models/bo105.xml", "models/bo105.xml", 200);
}

// Two different aircraft: an articulated blade-element rotor and a teetering one.
TEST(Threads, TwoDifferentModelsMatchSequentialBitForBit) {
    expectThreadedEqualsSequential("models/uh60a_articulated.xml", "models/teeter2.xml", 200);
}
