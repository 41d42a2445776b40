// Writes the FMU's modelDescription.xml (FMI 2.0, section 2.2) from the variable table, with the
// inputs' start values read from the default model: describe_fmu MODEL_FILE OUT.xml
#include "FmuVariables.h"

#include "rotorsim/plugin/Abi.h"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>

using namespace rotorsim;

namespace {
// SI base-unit exponents of the units the variables use (FMI 2.0 section 2.2.2)
const std::map<std::string, std::string> kUnits = {
    {"m", "m=\"1\""}, {"rad", "rad=\"1\""}, {"m/s", "m=\"1\" s=\"-1\""}, {"rad/s", "rad=\"1\" s=\"-1\""},
    {"W", "kg=\"1\" m=\"2\" s=\"-3\""}, {"N", "kg=\"1\" m=\"1\" s=\"-2\""}, {"N.m", "kg=\"1\" m=\"2\" s=\"-2\""}};

std::string num(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

void writeHeader(std::ostream& o) {
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"rotorsim\" guid=\"" << fmu::kGuid << "\"\n"
      << "  description=\"rotorsim blade-element helicopter (parameter model_file: a model of resources/models or an absolute path)\"\n"
      << "  generationTool=\"rotorsim " << ROTORSIM_VERSION_STRING << "\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">\n"
      << "  <CoSimulation modelIdentifier=\"rotorsim\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\"\n"
      << "    maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\"\n"
      << "    canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\"\n"
      << "    providesDirectionalDerivative=\"false\"/>\n  <UnitDefinitions>\n";
    for (const auto& [name, base] : kUnits) o << "    <Unit name=\"" << name << "\"><BaseUnit " << base << "/></Unit>\n";
    o << "  </UnitDefinitions>\n  <LogCategories>\n    <Category name=\"logStatusError\"/>\n    <Category name=\"logStatusWarning\"/>\n"
      << "    <Category name=\"logAll\"/>\n  </LogCategories>\n"
      << "  <DefaultExperiment startTime=\"0\" stopTime=\"10\" stepSize=\"" << num(1.0 / 60) << "\"/>\n";
}
} // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::cerr << "usage: describe_fmu MODEL_FILE OUT.xml\n";
        return 2;
    }
    try {
        const Simulation sim(loadModel(argv[1]));
        std::ofstream o(argv[2]);
        writeHeader(o);
        o << "  <ModelVariables>\n    <ScalarVariable name=\"" << fmu::kModelFileName << "\" valueReference=\"" << fmu::kModelFileVr
          << "\" causality=\"parameter\" variability=\"fixed\" description=\"model file\">\n      <String start=\"" << fmu::kDefaultModelFile
          << "\"/>\n    </ScalarVariable>\n";
        std::vector<int> outputs;
        int index = 1;
        for (const auto& v : fmu::realVariables()) {
            ++index;
            const bool in = v.causality == fmu::Causality::Input;
            o << "    <ScalarVariable name=\"" << v.name << "\" valueReference=\"" << v.vr << "\" causality=\"" << (in ? "input" : "output")
              << "\" variability=\"continuous\" description=\"" << v.description << "\">\n      <Real";
            if (v.unit != "1") o << " unit=\"" << v.unit << "\"";
            if (in) o << " start=\"" << num(sim.hasProperty(v.property) ? sim.getProperty(v.property) : 0.0) << "\"";
            o << "/>\n    </ScalarVariable>\n";
            if (!in) outputs.push_back(index);
        }
        o << "  </ModelVariables>\n  <ModelStructure>\n    <Outputs>\n";
        for (int i : outputs) o << "      <Unknown index=\"" << i << "\"/>\n";
        o << "    </Outputs>\n    <InitialUnknowns>\n";
        for (int i : outputs) o << "      <Unknown index=\"" << i << "\"/>\n";
        o << "    </InitialUnknowns>\n  </ModelStructure>\n</fmiModelDescription>\n";
        if (!o) throw std::runtime_error(std::string("cannot write ") + argv[2]);
    } catch (const std::exception& e) {
        std::cerr << "describe_fmu: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
