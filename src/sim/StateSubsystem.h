// A Simbody subsystem that owns a block of continuous states (Z) for one of
// our systems (inflow, engines, flight controls): how many, what to do at
// Stage::Time, and the derivatives at Stage::Acceleration. Private header.
#pragma once
#include <Simbody.h>

#include <functional>
#include <string>

namespace rotorsim {

struct StateSubsystemCallbacks {
    std::function<int()> count;                                            ///< number of Z
    std::function<void(const SimTK::State&, const SimTK::Vector& z)> atTime; ///< may be empty
    std::function<void(const SimTK::State&, const SimTK::Vector& z, SimTK::Vector& zdot)> derivatives;
};

class StateSubsystem : public SimTK::Subsystem {
public:
    /// Adds itself to \\p sys.
    StateSubsystem(SimTK::MultibodySystem& sys, const std::string& name, StateSubsystemCallbacks cb) {
        adoptSubsystemGuts(new Guts(name, std::move(cb)));
        sys.adoptSubsystem(*this);
    }

private:
    class Guts : public SimTK::Subsystem::Guts {
    public:
        Guts(const std::string& name, StateSubsystemCallbacks cb) : SimTK::Subsystem::Guts(name, "1"), m_cb(std::move(cb)) {}
        SimTK::Subsystem::Guts* cloneImpl() const override { return new Guts(*this); }
        int realizeSubsystemTopologyImpl(SimTK::State& s) const override {
            allocateZ(s, SimTK::Vector(m_cb.count(), 0.0));
            return 0;
        }
        int realizeSubsystemTimeImpl(const SimTK::State& s) const override {
            if (m_cb.atTime) m_cb.atTime(s, getZ(s));
            return 0;
        }
        int realizeSubsystemAccelerationImpl(const SimTK::State& s) const override {
            m_cb.derivatives(s, getZ(s), updZDot(s));
            return 0;
        }

    private:
        StateSubsystemCallbacks m_cb;
    };
};

} // namespace rotorsim
