// Small mass-property helpers shared by the rotor expansion and the checks.
#pragma once
#include "rotorsim/Model.h"

namespace rotorsim {

/// A positive mass is at least 1 mg (docs/model-format.md, "Physical ranges"): 5e-324 kg is no part
/// of an aircraft and makes the multibody solver's mass matrix singular; 0 is a massless part.
inline constexpr double kMinPositiveMass = 1e-6; // [kg]

/// Combine two mass properties given in the same frame (parallel-axis theorem).
MassProperties combineMass(const MassProperties& a, const MassProperties& b);
/// Shift a mass property's frame origin: the result is expressed in a frame
/// whose origin sits at \p p_OldNew (same axes).
MassProperties shiftOrigin(const MassProperties& m, const Vec3& p_OldNew);
/// Principal moments (ascending) of the central inertia.
void principalMoments(const MassProperties& m, double out[3]);

} // namespace rotorsim
