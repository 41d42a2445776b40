"""The C API from Python (ctypes, standard library only): 10 s of the default model at 1/60 s frames,
compared with the C++ library's own run (host_api's reference file) to 1e-12 relative.
Usage: python3 capi.py LIBROTORSIM.so MODELS_DIR REFERENCE.csv"""
import ctypes
import sys


class RigidBodyState(ctypes.Structure):
    _fields_ = [("time", ctypes.c_double), ("p_GC_G", ctypes.c_double * 3), ("q_GB", ctypes.c_double * 4),
                ("euler", ctypes.c_double * 3), ("v_GC_B", ctypes.c_double * 3), ("v_GC_G", ctypes.c_double * 3),
                ("w_GB_B", ctypes.c_double * 3), ("a_GC_B", ctypes.c_double * 3), ("b_GB_B", ctypes.c_double * 3),
                ("airspeed", ctypes.c_double), ("alpha", ctypes.c_double), ("beta", ctypes.c_double),
                ("mass", ctypes.c_double)]


def main():
    lib = ctypes.CDLL(sys.argv[1])
    lib.rotorsim_last_error.restype = ctypes.c_char_p
    lib.rotorsim_get_time.restype = ctypes.c_double
    lib.rotorsim_advance.argtypes = [ctypes.c_void_p, ctypes.c_double]
    lib.rotorsim_get_property.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.POINTER(ctypes.c_double)]
    lib.rotorsim_get_rigid_body_state.argtypes = [ctypes.c_void_p, ctypes.POINTER(RigidBodyState)]
    lib.rotorsim_get_time.argtypes = [ctypes.c_void_p]
    lib.rotorsim_destroy.argtypes = [ctypes.c_void_p]
    sim = ctypes.c_void_p()
    if lib.rotorsim_create((sys.argv[2] + "/uh60a.xml").encode(), ctypes.byref(sim)) != 0:
        print("FAIL: rotorsim_create:", lib.rotorsim_last_error().decode())
        return 1
    with open(sys.argv[3]) as f:
        ref = [[float(x) for x in line.split(",")] for line in f.read().splitlines()[1:]]
    worst, status = 0.0, 0
    s, v = RigidBodyState(), ctypes.c_double()
    for k in range(600):
        status |= lib.rotorsim_advance(sim, 1.0 / 60)
        status |= lib.rotorsim_get_rigid_body_state(sim, ctypes.byref(s))
        status |= lib.rotorsim_get_property(sim, b"rotor/main/omega_rad_s", ctypes.byref(v))
        got = list(s.p_GC_G) + list(s.euler) + list(s.v_GC_B) + list(s.w_GB_B) + [v.value]
        for g, r in zip(got, ref[k][1:]):
            worst = max(worst, abs(g - r) / max(abs(r), 1e-3))
    failures = 0
    for ok, what in [(status == 0, "600 frames of 1/60 s, every status ROTORSIM_OK (t = %.6f s)" % lib.rotorsim_get_time(sim)),
                     (worst <= 1e-12, "the Python ctypes run equals the C++ library's run to 1e-12 relative (worst %.3g)" % worst)]:
        print("PASS:" if ok else "FAIL:", what)
        failures += 0 if ok else 1
    bad = ctypes.c_double()
    st = lib.rotorsim_get_property(sim, b"no/such", ctypes.byref(bad))
    ok = st == 2 and b"no/such" in lib.rotorsim_last_error()
    print("PASS:" if ok else "FAIL:", "an unknown property: status 2 and a message naming it")
    failures += 0 if ok else 1
    lib.rotorsim_destroy(sim)
    print("capi.py: %d failure(s)" % failures)
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
