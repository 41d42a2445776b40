// The C API (rotorsim/rotorsim_c.h) over the C++ API: every C++ exception becomes a status and
// the calling thread's last-error message.
#include "rotorsim/rotorsim_c.h"

#include "rotorsim/Error.h"
#include "rotorsim/Simulation.h"
#include "rotorsim/plugin/Abi.h"

#include <exception>
#include <new>
#include <string>
#include <vector>

struct rotorsim_sim {
    rotorsim::Simulation sim;
    std::vector<std::string> names; ///< property names, for rotorsim_property_name
    std::vector<char> writable;
};
struct rotorsim_snapshot {
    rotorsim::Snapshot snap;
};

namespace {
thread_local std::string g_lastError;

/// Run \p f; map what it throws to a status.
template <class F>
rotorsim_status guard(F&& f) {
    g_lastError.clear();
    try {
        f();
        return ROTORSIM_OK;
    } catch (const rotorsim::ModelError& e) {
        g_lastError = e.what();
        return ROTORSIM_MODEL_ERROR;
    } catch (const rotorsim::UsageError& e) {
        g_lastError = e.what();
        return ROTORSIM_USAGE_ERROR;
    } catch (const rotorsim::DivergenceError& e) {
        g_lastError = e.what();
        return ROTORSIM_DIVERGED;
    } catch (const std::bad_alloc&) {
        g_lastError = "out of memory";
    } catch (const std::exception& e) {
        g_lastError = e.what();
    } catch (...) {
        g_lastError = "unknown error";
    }
    return ROTORSIM_ERROR;
}

void need(const void* p, const char* what) {
    if (!p) throw rotorsim::UsageError(std::string(what) + " is NULL");
}
rotorsim::Vec3 vec(const double* v) { return {v[0], v[1], v[2]}; }
void put(const rotorsim::Vec3& v, double* out) {
    out[0] = v.x;
    out[1] = v.y;
    out[2] = v.z;
}

rotorsim_status create(const char* file, double dt, rotorsim_sim** out) {
    return guard([&] {
        need(file, "model_file");
        need(out, "out");
        *out = nullptr;
        rotorsim::SimulationOptions o;
        o.dt = dt > 0 ? dt : 0;
        auto* h = new rotorsim_sim{rotorsim::Simulation(rotorsim::loadModel(file), o), {}, {}};
        for (const auto& p : h->sim.listProperties("*")) {
            h->names.push_back(p.name);
            h->writable.push_back(p.access == rotorsim::PropertyAccess::ReadWrite ? 1 : 0);
        }
        *out = h;
    });
}
} // namespace

extern "C" {

const char* rotorsim_version(void) { return ROTORSIM_VERSION_STRING; }
const char* rotorsim_last_error(void) { return g_lastError.c_str(); }

rotorsim_status rotorsim_create(const char* model_file, rotorsim_sim** out) { return create(model_file, 0, out); }
rotorsim_status rotorsim_create_with_step(const char* model_file, double dt, rotorsim_sim** out) {
    return create(model_file, dt, out);
}
void rotorsim_destroy(rotorsim_sim* sim) { delete sim; }

double rotorsim_get_time(const rotorsim_sim* sim) { return sim ? sim->sim.getTime() : 0; }
double rotorsim_get_step_size(const rotorsim_sim* sim) { return sim ? sim->sim.getStepSize() : 0; }
long rotorsim_get_step_count(const rotorsim_sim* sim) { return sim ? sim->sim.getStepCount() : 0; }

rotorsim_status rotorsim_step(rotorsim_sim* sim) {
    return guard([&] {
        need(sim, "sim");
        sim->sim.step();
    });
}
rotorsim_status rotorsim_advance(rotorsim_sim* sim, double host_dt) {
    return guard([&] {
        need(sim, "sim");
        sim->sim.advance(host_dt);
    });
}
rotorsim_status rotorsim_advance_to(rotorsim_sim* sim, double t) {
    return guard([&] {
        need(sim, "sim");
        sim->sim.advanceTo(t);
    });
}

rotorsim_status rotorsim_get_property(const rotorsim_sim* sim, const char* name, double* value) {
    return guard([&] {
        need(sim, "sim");
        need(name, "name");
        need(value, "value");
        *value = sim->sim.getProperty(name);
    });
}
rotorsim_status rotorsim_set_property(rotorsim_sim* sim, const char* name, double value) {
    return guard([&] {
        need(sim, "sim");
        need(name, "name");
        sim->sim.setProperty(name, value);
    });
}
int rotorsim_has_property(const rotorsim_sim* sim, const char* name) { return sim && name && sim->sim.hasProperty(name) ? 1 : 0; }
int rotorsim_property_count(const rotorsim_sim* sim) { return sim ? static_cast<int>(sim->names.size()) : 0; }
const char* rotorsim_property_name(const rotorsim_sim* sim, int i) {
    if (!sim || i < 0 || i >= static_cast<int>(sim->names.size())) return nullptr;
    return sim->names[static_cast<size_t>(i)].c_str();
}
int rotorsim_property_writable(const rotorsim_sim* sim, int i) {
    if (!sim || i < 0 || i >= static_cast<int>(sim->names.size())) return 0;
    return sim->writable[static_cast<size_t>(i)];
}

rotorsim_status rotorsim_get_rigid_body_state(const rotorsim_sim* sim, rotorsim_rigid_body_state* out) {
    return guard([&] {
        need(sim, "sim");
        need(out, "out");
        const rotorsim::RigidBodyState r = sim->sim.getRigidBodyState();
        out->time = r.time;
        put(r.p_GC_G, out->p_GC_G);
        for (int k = 0; k < 4; ++k) out->q_GB[k] = r.q_GB[static_cast<size_t>(k)];
        put(r.euler, out->euler);
        put(r.v_GC_B, out->v_GC_B);
        put(r.v_GC_G, out->v_GC_G);
        put(r.w_GB_B, out->w_GB_B);
        put(r.a_GC_B, out->a_GC_B);
        put(r.b_GB_B, out->b_GB_B);
        out->airspeed = r.airspeed;
        out->alpha = r.alpha;
        out->beta = r.beta;
        out->mass = r.mass;
    });
}
rotorsim_status rotorsim_set_flight_state(rotorsim_sim* sim, const double p_GC_G[3], const double euler[3], const double v_GC_B[3],
                                          const double w_GB_B[3]) {
    return guard([&] {
        need(sim, "sim");
        need(p_GC_G, "p_GC_G");
        need(euler, "euler");
        need(v_GC_B, "v_GC_B");
        need(w_GB_B, "w_GB_B");
        rotorsim::FlightState f;
        f.p_GC_G = vec(p_GC_G);
        f.euler = vec(euler);
        f.v_GC_B = vec(v_GC_B);
        f.w_GB_B = vec(w_GB_B);
        sim->sim.setFlightState(f);
    });
}

rotorsim_status rotorsim_set_external_load(rotorsim_sim* sim, const char* part, const double force[3], const double moment[3],
                                           const double p_PX_P[3], int part_axes) {
    return guard([&] {
        need(sim, "sim");
        need(part, "part");
        rotorsim::ExternalLoad l;
        if (force) l.force = vec(force);
        if (moment) l.moment = vec(moment);
        if (p_PX_P) l.p_PX_P = vec(p_PX_P);
        l.partAxes = part_axes != 0;
        sim->sim.setExternalLoad(part, l);
    });
}
rotorsim_status rotorsim_clear_external_loads(rotorsim_sim* sim) {
    return guard([&] {
        need(sim, "sim");
        sim->sim.clearExternalLoads();
    });
}
rotorsim_status rotorsim_set_wind(rotorsim_sim* sim, const double wind_G[3]) {
    return guard([&] {
        need(sim, "sim");
        need(wind_G, "wind_G");
        sim->sim.setWind(vec(wind_G));
    });
}

rotorsim_status rotorsim_snapshot_take(const rotorsim_sim* sim, rotorsim_snapshot** out) {
    return guard([&] {
        need(sim, "sim");
        need(out, "out");
        *out = new rotorsim_snapshot{sim->sim.snapshot()};
    });
}
rotorsim_status rotorsim_snapshot_restore(rotorsim_sim* sim, const rotorsim_snapshot* snap) {
    return guard([&] {
        need(sim, "sim");
        need(snap, "snap");
        sim->sim.restore(snap->snap);
    });
}
void rotorsim_snapshot_free(rotorsim_snapshot* snap) { delete snap; }
rotorsim_status rotorsim_reset(rotorsim_sim* sim) {
    return guard([&] {
        need(sim, "sim");
        sim->sim.reset();
    });
}

int rotorsim_state_size(const rotorsim_sim* sim) { return sim ? static_cast<int>(sim->sim.getStateVector().size()) : 0; }
rotorsim_status rotorsim_get_state_vector(const rotorsim_sim* sim, double* y, int n) {
    return guard([&] {
        need(sim, "sim");
        need(y, "y");
        const auto v = sim->sim.getStateVector();
        if (n != static_cast<int>(v.size()))
            throw rotorsim::UsageError("state vector: expected " + std::to_string(v.size()) + " values, got " + std::to_string(n));
        std::copy(v.begin(), v.end(), y);
    });
}
rotorsim_status rotorsim_set_state_vector(rotorsim_sim* sim, const double* y, int n) {
    return guard([&] {
        need(sim, "sim");
        need(y, "y");
        if (n < 0) throw rotorsim::UsageError("state vector: negative length");
        sim->sim.setStateVector(std::vector<double>(y, y + n));
    });
}

} // extern "C"
