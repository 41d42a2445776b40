// The analytic rotor's parameters from its model description. Plain C++.
#pragma once
#include "aero/BaileyRotor.h"
#include "rotorsim/Model.h"

#include <cmath>

namespace rotorsim {

inline aero::BaileyRotorParams baileyParams(const BaileyRotorDesc& d) {
    aero::BaileyRotorParams p;
    p.blades = d.blades;
    p.radius = d.radius;
    p.chord = d.chord;
    p.liftSlope = d.liftSlope;
    p.cd0 = d.cd0;
    p.twist = d.twist;
    p.tipLoss = d.tipLoss;
    p.flapInertia = d.flapInertia;
    p.flapSpring = d.flapSpring;
    p.tanDelta3 = std::tan(d.delta3);
    return p;
}

} // namespace rotorsim
