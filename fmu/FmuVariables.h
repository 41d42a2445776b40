// The FMU's variables, in one table: the FMU binary reads and writes through it, and the build's
// modelDescription.xml is written from it (fmu/DescribeFmu.cpp). Plain C++ (the host API).
#pragma once
#include "rotorsim/Simulation.h"

#include <string>
#include <vector>

namespace rotorsim::fmu {

enum class Causality { Parameter, Input, Output };

/// One real variable. An input is written to the property \c property (when the model has it);
/// an output is read by \c read.
struct RealVariable {
    unsigned vr;
    std::string name, unit, description;
    Causality causality;
    std::string property;                               ///< inputs: the property written
    double (*read)(const Simulation&, const std::string& rotor) = nullptr; ///< outputs
};

const std::vector<RealVariable>& realVariables();

/// The string parameter naming the model file (value reference 0): an absolute path, or a path
/// relative to the FMU's resources/models directory.
constexpr unsigned kModelFileVr = 0;
constexpr const char* kModelFileName = "model_file";
constexpr const char* kDefaultModelFile = "uh60a.xml";
/// The FMU's identity (modelDescription guid): changes with the variable table.
constexpr const char* kGuid = "{6b7c2f1e-rotorsim-fmi2-cs-0001}";

} // namespace rotorsim::fmu
