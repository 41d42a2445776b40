// The compact <rotor> element as read from a model file, before it is
// expanded into parts (RotorExpansion.cpp). SI units, radians.
#pragma once
#include "rotorsim/Model.h"

#include <string>
#include <vector>

namespace rotorsim {

enum class HingeType { Flap, Lag, Feather, Teeter };

struct HingeSpec {
    HingeType type = HingeType::Flap;
    double offset = 0;  ///< distance of the hinge from the shaft axis [m]
    double delta3 = 0;  ///< flap hinge skew: pitch-flap coupling, pitch change = -tan(delta3) x flap [rad]
    HingeSpring spring;
    double initialAngle = 0, initialRate = 0;
    MassProperties mass; ///< optional mass of the hinge part itself (default massless)
    bool active = true;  ///< feathering only: false = locked at zero pitch
    int line = 0;
};

/// Blade structural properties at one radial station (r from the shaft axis).
struct BladeStation {
    double r = 0;         ///< [m]
    double mass = 0;      ///< [kg/m]
    double eiFlap = 0;    ///< [N m^2]
    double eiLag = 0;     ///< [N m^2]
    double gj = 0;        ///< [N m^2]
    double iTorsion = 0;  ///< torsional inertia per length [kg m]
};

struct BladeSpec {
    int segments = 1;
    bool elasticFlap = false, elasticLag = false, elasticTorsion = false;
    // lumped rigid blade (about the outermost hinge), used when stations is empty
    bool lumped = false;
    double mass = 0, firstMoment = 0, flapInertia = 0, lagInertia = -1, torsionInertia = 0;
    std::vector<BladeStation> stations;
    double rootRadius = -1;      ///< where the blade structure starts [m]; <0: the outermost hinge
    double dampingFactor = 0;    ///< stiffness-proportional damping of segment joints, c = factor * k [s]
    int line = 0;
};

struct RotorSpec {
    std::string name;
    std::string parent;
    int blades = 0;
    int direction = 1;
    Vec3 location;
    double shaftTiltForward = 0, shaftTiltRight = 0;
    bool hasHubOrientation = false;
    Vec3 hubOrientation; ///< hub joint frame (z along the rotation axis, the thrust direction) in the parent
    double radius = 0, speed = 0;
    double initialAzimuth = 0;
    RotorDrive drive;
    EngineSystemDesc engines;
    SwashplateControls controls;
    FeatheringMode feathering = FeatheringMode::PitchLink;
    double pitchLinkStiffness = 0, pitchLinkDamping = -1;
    RotorAeroDesc aero;
    double hubMass = 0, hubPolarInertia = 0, hubTransverseInertia = 0;
    std::vector<HingeSpec> hinges;   ///< in order from the hub outwards
    BladeSpec blade;
    std::string file;
    int line = 0;
};

/// Expand a compact rotor into parts and a RotorDesc appended to \p model.
/// Throws ModelError on inconsistent data.
void expandRotor(const RotorSpec& spec, ModelDesc& model);

} // namespace rotorsim
