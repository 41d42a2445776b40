#include "sim/Integrators.h"

#include <vector>

namespace rotorsim {

using namespace SimTK;

namespace {

constexpr double kProjectionTolerance = 1e-10; // constraint error left after a step [rad]

/// An explicit Runge-Kutta method: stages c_i, coefficients a_ij (j < i) and weights b_j / den
/// [Hairer, Norsett & Wanner, Solving Ordinary Differential Equations I, 2nd ed. 1993, II.1, Table 1.1-1.2].
struct Tableau {
    int stages;
    double c[4];
    double a[4][3];
    double bNum[4], bDen; ///< weights as integers over a common denominator (the classic RK4 sum, bit for bit)
};
/// Classic fourth-order [Kutta 1901; Hairer et al., Table II.1.2 left].
constexpr Tableau kClassicRK4{4, {0, 0.5, 0.5, 1}, {{}, {0.5}, {0, 0.5}, {0, 0, 1}}, {1, 2, 2, 1}, 6};
/// Kutta's third-order method [Hairer et al., Table II.1.1 right: c = 0, 1/2, 1; b = 1/6, 4/6, 1/6].
constexpr Tableau kKutta3{3, {0, 0.5, 1}, {{}, {0.5}, {-1, 2}}, {1, 4, 1}, 6};
/// Heun's second-order method, the explicit trapezoidal rule [Hairer et al., II.1, eq. 1.7].
constexpr Tableau kHeun2{2, {0, 1}, {{}, {1}}, {1, 1}, 2};

/// Our own fixed-step explicit Runge-Kutta over y = (q, u, z), then the free root's quaternion
/// normalised (or the constraints projected) and prescribed motion applied.
class ExplicitRKStepper : public Stepper {
public:
    ExplicitRKStepper(const MultibodySystem& sys, const StepperNeeds& n, const Tableau& t) : m_sys(sys), m_needs(n), m_t(t) {}
    void initialize(const State& s) override {
        m_state = s;
        m_sys.realize(m_state, Stage::Velocity);
        findQuaternions();
    }
    const State& getState() const override { return m_state; }
    State& updState() override { return m_state; }
    int getStagesPerStep() const override { return m_t.stages; }
    void setPrescribing(bool on) override { m_prescribe = on; }

    void step(double h) override {
        const double t0 = m_state.getTime();
        m_y0 = m_state.getY();
        // an output read since the last step (the stand's loads, an acceleration channel) has
        // already evaluated the start state: its derivatives are k1, bit for bit
        if (m_state.getSystemStage() >= Stage::Acceleration) m_k[0] = m_state.getYDot();
        else eval(t0, m_y0, m_k[0]);
        for (int i = 1; i < m_t.stages; ++i) {
            m_tmp = m_y0;
            for (int j = 0; j < i; ++j)
                if (m_t.a[i][j] != 0) m_tmp += (m_t.a[i][j] * h) * m_k[j];
            eval(t0 + m_t.c[i] * h, m_tmp, m_k[i]);
        }
        m_sum = m_t.bNum[0] * m_k[0];
        for (int j = 1; j < m_t.stages; ++j) m_sum += m_t.bNum[j] * m_k[j];
        m_tmp = m_y0 + (h / m_t.bDen) * m_sum;
        m_state.setTime(t0 + h);
        m_state.updY() = m_tmp;
        if (m_needs.motions || m_prescribe) m_sys.prescribe(m_state);
        if (m_needs.constraints) m_sys.project(m_state, kProjectionTolerance);
        else if (m_needs.quaternions) normalizeQuaternions();
        // realized to Velocity lazily, when a channel is read
    }

private:
    void eval(double t, const Vector& y, Vector& ydot) {
        m_state.setTime(t);
        m_state.updY() = y;
        if (m_needs.motions || m_prescribe) m_sys.prescribe(m_state);
        m_sys.realize(m_state, Stage::Acceleration);
        ydot = m_state.getYDot();
    }

    /// The q index of each Free or Ball mobilizer's quaternion (its first four q in Simbody's
    /// layout); m_ownQuaternions false when another mobilizer also has one (Simbody's routine then).
    void findQuaternions() {
        const SimbodyMatterSubsystem& matter = m_sys.getMatterSubsystem();
        m_quatQ.clear();
        for (MobilizedBodyIndex i(1); i < matter.getNumBodies(); ++i) {
            const MobilizedBody& mb = matter.getMobilizedBody(i);
            if (MobilizedBody::Free::isInstanceOf(mb) || MobilizedBody::Ball::isInstanceOf(mb)) m_quatQ.push_back(mb.getFirstQIndex(m_state));
        }
        m_ownQuaternions = !matter.getUseEulerAngles(m_state) && int(m_quatQ.size()) == matter.getNumQuaternionsInUse(m_state);
    }
    /// q <- q / |q| for each quaternion, Simbody's own formula, without the Position-stage
    /// realization its normalizeQuaternions does first (98 % of that call's cost on 42 bodies).
    void normalizeQuaternions() {
        if (!m_ownQuaternions) {
            m_sys.realize(m_state, Stage::Time);
            m_sys.getMatterSubsystem().normalizeQuaternions(m_state);
            return;
        }
        Vector& q = m_state.updQ();
        for (int i : m_quatQ) {
            Vec4 quat(q[i], q[i + 1], q[i + 2], q[i + 3]);
            quat = quat / quat.norm();
            for (int k = 0; k < 4; ++k) q[i + k] = quat[k];
        }
    }

    const MultibodySystem& m_sys;
    StepperNeeds m_needs;
    std::vector<int> m_quatQ;
    bool m_ownQuaternions = false;
    bool m_prescribe = false;
    Tableau m_t;
    State m_state;
    Vector m_y0, m_k[4], m_sum, m_tmp;
};

template <class Integ>
class SimbodyStepper : public Stepper {
public:
    SimbodyStepper(const MultibodySystem& sys, int stages) : m_sys(sys), m_stages(stages) {}
    void initialize(const State& s) override {
        m_integ = std::make_unique<Integ>(m_sys);
        m_integ->setConstraintTolerance(1e-9);
        m_integ->setAllowInterpolation(false);
        m_integ->setReturnEveryInternalStep(false);
        m_h = 0;
        m_initState = s;
        m_sys.realize(m_initState, Stage::Velocity);
        m_initialized = false;
    }
    const State& getState() const override { return m_initialized ? m_integ->getState() : m_initState; }
    State& updState() override {
        // the integrator restarts from the changed state at the next step
        if (m_initialized) m_initState = m_integ->getState();
        m_initialized = false;
        return m_initState;
    }
    int getStagesPerStep() const override { return m_stages; }
    void step(double h) override {
        if (!m_initialized || h != m_h) {
            const State s = m_initialized ? m_integ->getState() : m_initState;
            m_integ = std::make_unique<Integ>(m_sys);
            m_integ->setFixedStepSize(h);
            m_integ->setConstraintTolerance(1e-9);
            m_integ->setAllowInterpolation(false);
            m_integ->initialize(s);
            m_h = h;
            m_initialized = true;
        }
        const double target = m_integ->getTime() + h;
        m_integ->stepTo(target);
    }

private:
    const MultibodySystem& m_sys;
    int m_stages;
    std::unique_ptr<Integ> m_integ;
    State m_initState;
    double m_h = 0;
    bool m_initialized = false;
};

} // namespace

std::unique_ptr<Stepper> makeStepper(IntegratorKind kind, const MultibodySystem& system, const StepperNeeds& needs) {
    switch (kind) {
    case IntegratorKind::RK4: return std::make_unique<ExplicitRKStepper>(system, needs, kClassicRK4);
    case IntegratorKind::Kutta3: return std::make_unique<ExplicitRKStepper>(system, needs, kKutta3);
    case IntegratorKind::Heun2: return std::make_unique<ExplicitRKStepper>(system, needs, kHeun2);
    case IntegratorKind::RK3: return std::make_unique<SimbodyStepper<RungeKutta3Integrator>>(system, 3);
    case IntegratorKind::SemiExplicitEuler2: return std::make_unique<SimbodyStepper<SemiExplicitEuler2Integrator>>(system, 2);
    case IntegratorKind::RKMerson: return std::make_unique<SimbodyStepper<RungeKuttaMersonIntegrator>>(system, 5);
    }
    return std::make_unique<ExplicitRKStepper>(system, needs, kClassicRK4);
}

} // namespace rotorsim
