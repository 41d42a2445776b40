// Fixed-step time integration of the Simbody system. Each stepper owns the
// current State. RK4 is our own classic 4-stage Runge-Kutta over y = (q,u,z)
// followed by constraint projection; the others wrap Simbody's integrators
// with a fixed step.
#pragma once
#include "rotorsim/Model.h"

#include <Simbody.h>

#include <memory>

namespace rotorsim {
namespace framework {
class ComponentSubsystem;
}

class Stepper {
public:
    virtual ~Stepper() = default;
    /// Take over \p s as the current state (start, or after a mass change).
    virtual void initialize(const SimTK::State& s) = 0;
    /// Advance the current state by h.
    virtual void step(double h) = 0;
    virtual const SimTK::State& getState() const = 0;
    /// The current state for a change between steps (an input, a parameter); the next step
    /// starts from the changed state.
    virtual SimTK::State& updState() = 0;
    /// Apply prescribed motion at every stage from now on (a hold switched on); Simbody's own
    /// integrators always do.
    virtual void setPrescribing(bool) {}
    /// Number of derivative evaluations per step (for documentation/bench).
    virtual int getStagesPerStep() const = 0;
};

/// What the RK4 stepper must do besides integrating: project constraints,
/// normalise the free root's quaternion, apply prescribed motion.
struct StepperNeeds {
    bool constraints = false, quaternions = false, motions = false;
    double jacobianInterval = 0.1; ///< ros2: simulated time between Jacobians [s]
    /// <slow_systems>: the subsystem whose slow states are sampled at every divisor-th step; nullptr for none
    const framework::ComponentSubsystem* slow = nullptr;
};

std::unique_ptr<Stepper> makeStepper(IntegratorKind kind, const SimTK::MultibodySystem& system, const StepperNeeds& needs);

} // namespace rotorsim
