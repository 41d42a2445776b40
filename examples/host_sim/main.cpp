// A host simulator's use of rotorsim: load a model file, step at a fixed
// rate, move a control while running, read named channels.
//   host_sim MODEL.xml
#include <rotorsim/Error.h>
#include <rotorsim/Model.h>
#include <rotorsim/Simulation.h>

#include <cmath>
#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    const char* path = argc > 1 ? argv[1] : "rotor.xml";
    try {
        rotorsim::ModelDesc model = rotorsim::loadModel(path);
        rotorsim::Simulation sim(model);
        std::printf("%s: %d bodies, %d mobilities, dt %.4g s\n", model.name.c_str(), sim.getNumBodies(),
                    sim.getNumMobilities(), sim.getStepSize());
        const std::string rotor = model.rotors.empty() ? "" : model.rotors.front().name;
        for (int frame = 0; frame < 50; ++frame) {          // a 50 Hz host frame
            if (!rotor.empty() && frame == 10) {
                // pilot input: collective +2 deg
                sim.setControl(rotor + ".theta0", sim.getControl(rotor + ".theta0") + 2 * M_PI / 180);
            }
            sim.advanceTo(0.02 * (frame + 1));
            if (frame % 10 == 9) {
                std::printf("t %.2f s  z %.3f m  theta %.3f deg", sim.getTime(), sim.getChannel("z_m"),
                            sim.getChannel("theta_deg"));
                if (!rotor.empty())
                    std::printf("  %s %.2f rad/s  b1 pitch %.3f deg  b1 flap %.4f deg", rotor.c_str(),
                                sim.getChannel(rotor + "_omega_rad_s"), sim.getChannel(rotor + "_b1_pitch_deg"),
                                sim.getChannel(rotor + "_b1_flap_deg"));
                std::printf("\n");
            }
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "host_sim: %s\n", e.what());
        return 1;
    }
}
