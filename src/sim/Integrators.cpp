#include "sim/Integrators.h"

#include "framework/ComponentSubsystem.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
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
/// A four-stage, third-order method for stiff overdamped modes (the blade segments' highest flap modes
/// under stiffness-proportional damping sit on the negative real axis: docs/performance.md). Its first
/// three stages are Kutta's third-order method; the fourth, again at c = 1, makes the stability
/// polynomial R(z) = 1 + z + z^2/2 + z^3/6 + z^4/54, whose interval on the negative real axis is
/// [-6.0, 0] against RK4's [-2.785, 0] (on the imaginary axis 2.08 against 2.83). Derived here from the
/// order conditions of order 3 [Hairer et al., II.2, Table 2.2: sum b = 1, sum b c = 1/2,
/// sum b c^2 = 1/3, sum b a c = 1/6] with c4 = 1, and the z^4 coefficient b^T A^2 c = b4 a43 = 1/54
/// chosen near the largest interval among R(z) = 1 + z + z^2/2 + z^3/6 + beta z^4 (6.03 at
/// beta = 0.018456, found by a scan; for a smaller beta the interior minimum of R(-x) near x = 4.4
/// drops below -1 and the interval collapses to 4.4): with beta = 1/54, R(-x) - 1 =
/// (x/54)((x - 3)^3 - 27), so the interval is exactly [-6, 0], and the tableau is rational:
/// b = (3, 12, 2, 1)/18, a41 = -2/3, a42 = 4/3, a43 = 1/3. It is not of order 4 (b^T A^2 c = 1/54).
constexpr Tableau kRk3x{4, {0, 0.5, 1, 1}, {{}, {0.5}, {-1, 2}, {-2.0 / 3, 4.0 / 3, 1.0 / 3}}, {3, 12, 2, 1}, 18};
/// Heun's second-order method, the explicit trapezoidal rule [Hairer et al., II.1, eq. 1.7].
constexpr Tableau kHeun2{2, {0, 1}, {{}, {1}}, {1, 1}, 2};

/// What our own fixed-step methods share: the state, one derivative evaluation of y = (q, u, z), and
/// the step's end (the free root's quaternion normalised or the constraints projected, prescribed
/// motion applied).
class OwnStepper : public Stepper {
public:
    OwnStepper(const MultibodySystem& sys, const StepperNeeds& n) : m_sys(sys), m_needs(n) {}
    void initialize(const State& s) override {
        m_state = s;
        m_sys.realize(m_state, Stage::Velocity);
        findQuaternions();
    }
    const State& getState() const override { return m_state; }
    State& updState() override { return m_state; }
    void setPrescribing(bool on) override { m_prescribe = on; }

protected:
    /// Multi-rate: true at a slow step's start (counts the step in the State); the start's evaluation
    /// is then the continuous model's.
    bool beginStep() {
        if (!m_needs.slow) return false;
        const bool start = m_needs.slow->advanceSlowPhase(m_state);
        if (start) m_needs.slow->beginSlowStep(m_state);
        else m_needs.slow->resumeHeldRates(m_state); // a derivative query since the last step showed the continuous model
        return start;
    }
    /// At a slow step's start, after evalStart: sample the slow systems at the start state (realized
    /// through Acceleration by evalStart) and hold them over the slow step; the start's derivative
    /// \p k0 takes the held rates without a second evaluation (the forces' samples are its own).
    void sampleSlowRates(Vector& k0) { m_needs.slow->sampleSlowRates(m_state, k0); }
    /// ydot = f(t, y); the state is left at (t, y), realized through Acceleration.
    void eval(double t, const Vector& y, Vector& ydot) {
        m_state.setTime(t);
        m_state.updY() = y;
        if (m_needs.motions || m_prescribe) m_sys.prescribe(m_state);
        m_sys.realize(m_state, Stage::Acceleration);
        ydot = m_state.getYDot();
    }
    /// f at the start state: an output read since the last step (the stand's loads, an acceleration
    /// channel) has already evaluated it, bit for bit.
    void evalStart(Vector& ydot) {
        if (m_state.getSystemStage() >= Stage::Acceleration) ydot = m_state.getYDot();
        else eval(m_state.getTime(), m_state.getY(), ydot);
    }
    void finishStep(double t, const Vector& y) {
        m_state.setTime(t);
        m_state.updY() = y;
        if (m_needs.motions || m_prescribe) m_sys.prescribe(m_state);
        if (m_needs.constraints) m_sys.project(m_state, kProjectionTolerance);
        else if (m_needs.quaternions) normalizeQuaternions();
        // realized to Velocity lazily, when a channel is read
    }

    const MultibodySystem& m_sys;
    StepperNeeds m_needs;
    State m_state;

private:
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

    std::vector<int> m_quatQ;
    bool m_ownQuaternions = false;
    bool m_prescribe = false;
};

/// Our own fixed-step explicit Runge-Kutta over y = (q, u, z).
class ExplicitRKStepper : public OwnStepper {
public:
    ExplicitRKStepper(const MultibodySystem& sys, const StepperNeeds& n, const Tableau& t) : OwnStepper(sys, n), m_t(t) {}
    int getStagesPerStep() const override { return m_t.stages; }

    /// The stage sums as plain loops over the contiguous vectors, each element in the same order of
    /// operations as SimTK's vector expressions (bit for bit the same results), without their
    /// temporaries and generic element access (8 % of the elastic Bo105's step: docs/performance.md).
    void step(double h) override {
        const bool slowStart = beginStep();
        const double t0 = m_state.getTime();
        m_y0 = m_state.getY();
        const int n = m_y0.size();
        m_tmp.resize(n);
        m_sum.resize(n);
        const double* y0 = m_y0.getContiguousScalarData();
        double* tmp = m_tmp.updContiguousScalarData();
        evalStart(m_k[0]);
        if (slowStart) sampleSlowRates(m_k[0]);
        for (int i = 1; i < m_t.stages; ++i) {
            for (int e = 0; e < n; ++e) tmp[e] = y0[e];
            for (int j = 0; j < i; ++j) {
                if (m_t.a[i][j] == 0) continue;
                const double c = m_t.a[i][j] * h;
                const double* k = m_k[j].getContiguousScalarData();
                for (int e = 0; e < n; ++e) tmp[e] += c * k[e];
            }
            eval(t0 + m_t.c[i] * h, m_tmp, m_k[i]);
        }
        double* sum = m_sum.updContiguousScalarData();
        const double* k0 = m_k[0].getContiguousScalarData();
        for (int e = 0; e < n; ++e) sum[e] = m_t.bNum[0] * k0[e];
        for (int j = 1; j < m_t.stages; ++j) {
            const double b = m_t.bNum[j];
            const double* k = m_k[j].getContiguousScalarData();
            for (int e = 0; e < n; ++e) sum[e] += b * k[e];
        }
        const double w = h / m_t.bDen;
        for (int e = 0; e < n; ++e) tmp[e] = y0[e] + w * sum[e];
        finishStep(t0 + h, m_tmp);
    }

private:
    Tableau m_t;
    Vector m_y0, m_k[4], m_sum, m_tmp;
};

/// The two-stage, second-order, L-stable Rosenbrock-W method ROS2 [Verwer, Spee, Blom & Hundsdorfer,
/// "A second-order Rosenbrock method applied to photochemical dispersion problems", SIAM J. Sci.
/// Comput. 20(4), 1999, eq. 2.2 with gamma = 1 + 1/sqrt(2)]:
///   (I - gamma h W) k1 = f(t, y),  (I - gamma h W) k2 = f(t + h, y + h k1) - 2 k1,
///   y+ = y + h (3/2 k1 + 1/2 k2).
/// For stiff blade-segment modes (up to 1e5 1/s): the stability function tends to 0 as z -> -inf
/// (L-stable), so no mode limits the step. A W-method keeps its order with any matrix W in place of
/// the Jacobian; W is the whole system's Jacobian by forward differences, taken only every
/// jacobianInterval of simulated time (and after initialize or a change of h). Measured
/// (docs/performance.md): a W that leaves out the blades' coupling to the hub and airframe keeps the
/// segment modes stable but loses the accuracy, and a W held over half a revolution of a two-bladed
/// rotor (whose inertia seen by the airframe turns with it) lets the teeter response drift.
class RosenbrockW2Stepper : public OwnStepper {
public:
    RosenbrockW2Stepper(const MultibodySystem& sys, const StepperNeeds& n) : OwnStepper(sys, n) {}
    void initialize(const State& s) override {
        OwnStepper::initialize(s);
        m_h = 0; // a new W at the next step
    }
    int getStagesPerStep() const override { return 2; }

    void step(double h) override {
        const bool slowStart = beginStep();
        const double t0 = m_state.getTime();
        m_y0 = m_state.getY();
        evalStart(m_f);
        if (slowStart) sampleSlowRates(m_f);
        if (h != m_h || t0 >= m_nextJacobian || t0 < m_lastJacobian) refresh(t0, h);
        solve(m_f, m_k1);
        m_tmp = m_y0 + h * m_k1;
        eval(t0 + h, m_tmp, m_f);
        m_f -= 2.0 * m_k1;
        solve(m_f, m_k2);
        m_tmp = m_y0 + (1.5 * h) * m_k1 + (0.5 * h) * m_k2;
        finishStep(t0 + h, m_tmp);
    }

private:
    static constexpr double kGamma = 1.0 + 0.70710678118654752440; ///< 1 + 1/sqrt(2): L-stable
    /// Forward-difference increment: sqrt(machine epsilon) relative, floor 1 (the states are radians,
    /// metres, m/s and rad/s of order 1) [Dennis & Schnabel, Numerical Methods for Unconstrained
    /// Optimization and Nonlinear Equations, 1983, sec. 5.4].
    static constexpr double kRelIncrement = 1.4901161193847656e-8;

    /// W = df/dy at (t0, y0) by forward differences, then the LU factors of I - gamma h W.
    void refresh(double t0, double h) {
        const int n = m_y0.size();
        m_w.resize(n, n);
        Vector yp = m_y0, fp;
        for (int j = 0; j < n; ++j) {
            const double dy = kRelIncrement * std::max(1.0, std::fabs(m_y0[j]));
            yp[j] = m_y0[j] + dy;
            eval(t0, yp, fp);
            for (int i = 0; i < n; ++i) m_w(i, j) = (fp[i] - m_f[i]) / dy;
            yp[j] = m_y0[j];
        }
        m_w *= -kGamma * h;
        m_w.diagonal().array() += 1.0;
        m_lu.compute(m_w);
        m_h = h;
        m_lastJacobian = t0;
        m_nextJacobian = t0 + std::max(m_needs.jacobianInterval, 0.5 * h);
    }
    /// x = (I - gamma h W)^-1 rhs
    void solve(const Vector& rhs, Vector& x) {
        const int n = rhs.size();
        m_rhs.resize(n);
        for (int i = 0; i < n; ++i) m_rhs[i] = rhs[i];
        m_sol = m_lu.solve(m_rhs);
        x.resize(n);
        for (int i = 0; i < n; ++i) x[i] = m_sol[i];
    }

    ::Eigen::MatrixXd m_w;
    ::Eigen::PartialPivLU<::Eigen::MatrixXd> m_lu;
    ::Eigen::VectorXd m_rhs, m_sol;
    double m_h = 0, m_lastJacobian = 0, m_nextJacobian = 0;
    Vector m_y0, m_f, m_k1, m_k2, m_tmp;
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
    case IntegratorKind::Rk3x: return std::make_unique<ExplicitRKStepper>(system, needs, kRk3x);
    case IntegratorKind::Ros2: return std::make_unique<RosenbrockW2Stepper>(system, needs);
    case IntegratorKind::RK3: return std::make_unique<SimbodyStepper<RungeKutta3Integrator>>(system, 3);
    case IntegratorKind::SemiExplicitEuler2: return std::make_unique<SimbodyStepper<SemiExplicitEuler2Integrator>>(system, 2);
    case IntegratorKind::RKMerson: return std::make_unique<SimbodyStepper<RungeKuttaMersonIntegrator>>(system, 5);
    }
    return std::make_unique<ExplicitRKStepper>(system, needs, kClassicRK4);
}

} // namespace rotorsim
