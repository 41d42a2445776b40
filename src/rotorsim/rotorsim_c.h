/* rotorsim C API: a simulation driven from C, Python (ctypes), MATLAB, Fortran or any host that
 * calls C. The same library and the same rules as the C++ API (rotorsim/Simulation.h):
 * SI units and radians; frames G (ground: north, east, down) and B (the root part's axes: x
 * forward, y right, z down); C the reference point (the aircraft's initial centre of mass).
 *
 *   rotorsim_sim* sim = NULL;
 *   if (rotorsim_create("models/uh60a.xml", &sim) != ROTORSIM_OK) puts(rotorsim_last_error());
 *   rotorsim_set_property(sim, "fcs/collective", 0.6);
 *   for (int i = 0; i < 600; ++i) rotorsim_advance(sim, 1.0 / 60.0);
 *   rotorsim_destroy(sim);
 *
 * Every call returns a status; a call that fails leaves the simulation as it was (a divergence
 * excepted: the simulation then stays at the state that blew up) and sets the message of the
 * calling thread's last error (rotorsim_last_error). One simulation is used by one thread at a
 * time; different simulations may run in different threads.
 */
#ifndef ROTORSIM_C_H
#define ROTORSIM_C_H

#include "rotorsim/Export.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef enum rotorsim_status {
    ROTORSIM_OK = 0,
    ROTORSIM_MODEL_ERROR = 1,  /* the model file is malformed: "FILE:LINE: <element>: reason" */
    ROTORSIM_USAGE_ERROR = 2,  /* a bad argument: unknown property, value out of range, NULL */
    ROTORSIM_DIVERGED = 3,     /* the simulation diverged: the message names the time and state */
    ROTORSIM_ERROR = 4         /* anything else (out of memory, I/O) */
} rotorsim_status;

typedef struct rotorsim_sim rotorsim_sim;
typedef struct rotorsim_snapshot rotorsim_snapshot;

/* The rigid-body state of the aircraft (free root part); see rotorsim/Flight.h. */
typedef struct rotorsim_rigid_body_state {
    double time;            /* [s] */
    double p_GC_G[3];       /* position of C in ground, north, east, down [m] */
    double q_GB[4];         /* attitude quaternion w, x, y, z */
    double euler[3];        /* phi, theta, psi (3-2-1 sequence) [rad] */
    double v_GC_B[3];       /* velocity of C, body axes u, v, w [m/s] */
    double v_GC_G[3];       /* velocity of C, ground axes [m/s] */
    double w_GB_B[3];       /* angular velocity p, q, r [rad/s] */
    double a_GC_B[3];       /* acceleration of C, body axes [m/s^2] */
    double b_GB_B[3];       /* angular acceleration, body axes [rad/s^2] */
    double airspeed;        /* true airspeed [m/s] */
    double alpha, beta;     /* incidence, sideslip [rad] */
    double mass;            /* [kg] */
} rotorsim_rigid_body_state;

/* The library version ("0.1.0"). */
ROTORSIM_API const char* rotorsim_version(void);
/* The message of the last failed call in this thread ("" if none). Valid until the next call. */
ROTORSIM_API const char* rotorsim_last_error(void);

/* Load a model file and build its simulation at the model's own step (dt <= 0) or at dt [s]. */
ROTORSIM_API rotorsim_status rotorsim_create(const char* model_file, rotorsim_sim** out);
ROTORSIM_API rotorsim_status rotorsim_create_with_step(const char* model_file, double dt, rotorsim_sim** out);
ROTORSIM_API void rotorsim_destroy(rotorsim_sim* sim);

/* Time [s], the model step [s], steps taken. */
ROTORSIM_API double rotorsim_get_time(const rotorsim_sim* sim);
ROTORSIM_API double rotorsim_get_step_size(const rotorsim_sim* sim);
ROTORSIM_API long rotorsim_get_step_count(const rotorsim_sim* sim);

/* One model step; one host frame of host_dt [s] (Simulation::advance: the state within half a
 * model step of the frame's end, no drift); stepping until time t [s]. */
ROTORSIM_API rotorsim_status rotorsim_step(rotorsim_sim* sim);
ROTORSIM_API rotorsim_status rotorsim_advance(rotorsim_sim* sim, double host_dt);
ROTORSIM_API rotorsim_status rotorsim_advance_to(rotorsim_sim* sim, double t);

/* The property tree (`rotorsim props MODEL` lists it): names end in their unit. */
ROTORSIM_API rotorsim_status rotorsim_get_property(const rotorsim_sim* sim, const char* name, double* value);
ROTORSIM_API rotorsim_status rotorsim_set_property(rotorsim_sim* sim, const char* name, double value);
ROTORSIM_API int rotorsim_has_property(const rotorsim_sim* sim, const char* name);
ROTORSIM_API int rotorsim_property_count(const rotorsim_sim* sim);
/* Name of property i (0 <= i < count), NULL outside; valid while the simulation lives. */
ROTORSIM_API const char* rotorsim_property_name(const rotorsim_sim* sim, int i);
/* 1 if property i can be written (an input or parameter), 0 if read-only or owned by another. */
ROTORSIM_API int rotorsim_property_writable(const rotorsim_sim* sim, int i);

/* The aircraft's rigid-body state; placing it (airborne starts): position, attitude (euler
 * phi, theta, psi), body velocity and rates of C. The rotor's own state is kept. */
ROTORSIM_API rotorsim_status rotorsim_get_rigid_body_state(const rotorsim_sim* sim, rotorsim_rigid_body_state* out);
ROTORSIM_API rotorsim_status rotorsim_set_flight_state(rotorsim_sim* sim, const double p_GC_G[3], const double euler[3],
                                                         const double v_GC_B[3], const double w_GB_B[3]);

/* A force [N] through point p_PX_P [m] (part frame) and a moment [N m] on a part, in the part's
 * axes (part_axes = 1) or in ground axes (0); held until changed or cleared. */
ROTORSIM_API rotorsim_status rotorsim_set_external_load(rotorsim_sim* sim, const char* part, const double force[3],
                                                          const double moment[3], const double p_PX_P[3], int part_axes);
ROTORSIM_API rotorsim_status rotorsim_clear_external_loads(rotorsim_sim* sim);
/* The steady wind in ground axes, north, east, down [m/s]. */
ROTORSIM_API rotorsim_status rotorsim_set_wind(rotorsim_sim* sim, const double wind_G[3]);

/* The whole state (time, every state variable, inputs and parameters, loads): take, return to,
 * free. A snapshot belongs to the simulation it was taken of. */
ROTORSIM_API rotorsim_status rotorsim_snapshot_take(const rotorsim_sim* sim, rotorsim_snapshot** out);
ROTORSIM_API rotorsim_status rotorsim_snapshot_restore(rotorsim_sim* sim, const rotorsim_snapshot* snap);
ROTORSIM_API void rotorsim_snapshot_free(rotorsim_snapshot* snap);
ROTORSIM_API rotorsim_status rotorsim_reset(rotorsim_sim* sim);

/* The continuous state as one vector (q, then u, then component states; Simulation::getStateVector):
 * its length, and a copy into y[0..n) (ROTORSIM_USAGE_ERROR if n differs). */
ROTORSIM_API int rotorsim_state_size(const rotorsim_sim* sim);
ROTORSIM_API rotorsim_status rotorsim_get_state_vector(const rotorsim_sim* sim, double* y, int n);
ROTORSIM_API rotorsim_status rotorsim_set_state_vector(rotorsim_sim* sim, const double* y, int n);

#ifdef __cplusplus
}
#endif

#endif /* ROTORSIM_C_H */
