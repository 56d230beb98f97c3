/* The inner loops' arithmetic per autopilot period, compiled: autopilot/loops.py's
 * Autopilot.step_py and autopilot/pid.py's PID step (those modules are the reference; the
 * tests hold this one to them bit for bit), on a bytearray of doubles (layout below).
 *
 * Why C: the autopilot runs at 20 Hz between JSBSim's steps, and as Python its five PIDs,
 * the turn coordination and the yaw washout cost ~5 us per period, the largest share of the
 * Python work per period in the loop. Every operation is written in Python's order (no FMA
 * on x86-64's baseline, no -ffast-math; the libm calls are those of Python's math module),
 * so the outputs and the loops' states are those of the Python step, bit for bit.
 *
 * Layout (doubles): per PID i (0 throttle, 1 heading, 2 roll, 3 altitude, 4 pitch) the
 * constants C[i][9] (kp, ki, kd, d_gain, du, rate limited, out_min, out_max, period) at
 * OC + 9 i and the state S[i][4] (integral, filtered derivative, last measurement, last
 * output) at OS + 4 i; then the autopilot's constants at OA (enum A_...) and the washed yaw
 * rate error at OW.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#include <math.h>

enum { KP, KI, KD, DG, DU, RL, LO, HI, T, N_C };
enum { V, PSI, ROLL, ALT, PITCH, N_PID };
enum {
    A_BANK_LIM, A_K_BETA, A_K_R, A_K_TURN, A_K_BANK, A_SCHED, A_WASHOUT, A_G,
    A_THROTTLE, A_ELEVATOR, A_AILERON, A_RUDDER, A_THETA, A_TWO_PI, A_COUNT
};
enum { OC = 0, OS = OC + N_C * N_PID, OA = OS + 4 * N_PID, OW = OA + A_COUNT, SIZE = OW + 1 };
enum { N_STATE = 17, N_CMD = 5 }; /* the AircraftState fields read, the AutopilotCommand's */

/* Python's float a % b for b > 0 (Objects/floatobject.c, float_rem) */
static double py_mod(double a, double b)
{
    double m = fmod(a, b);
    if (m != 0.0) {
        if ((b < 0) != (m < 0))
            m += b;
    }
    else
        m = copysign(0.0, b);
    return m;
}

/* autopilot/pid.py's step: ``has_err`` and ``has_rate`` say whether error and
 * measurement_rate were given (not None) */
static double pid(double *m, int i, double setpoint, double meas, double ff, int has_err,
                  double err, int has_rate, double rate)
{
    const double *c = m + OC + N_C * i;
    double *s = m + OS + 4 * i;
    double e = has_err ? err : setpoint - meas;
    double d;
    if (has_rate)
        d = -c[KD] * rate;
    else if (c[KD] != 0.0) {
        double raw = -c[KD] * (meas - s[2]) / c[T];
        d = s[1] + c[DG] * (raw - s[1]);
    }
    else
        d = 0.0;
    double integral = s[0];
    double unsat = ff + c[KP] * e + integral + d;
    double u = unsat;
    if (c[RL] != 0.0) {
        double lo = s[3] - c[DU], hi = s[3] + c[DU];
        u = u < lo ? lo : u > hi ? hi : u;
    }
    u = u < c[LO] ? c[LO] : u > c[HI] ? c[HI] : u;
    if (c[KI] != 0.0 && (u == unsat || ((u > unsat) == (c[KI] * e > 0))))
        integral += c[KI] * e * c[T];
    s[0] = integral;
    s[1] = d;
    s[2] = meas;
    s[3] = u;
    return u;
}

static int doubles(PyObject *seq, double *out, Py_ssize_t n)
{
    if (!PyTuple_Check(seq) || PyTuple_GET_SIZE(seq) < n) {
        PyErr_SetString(PyExc_TypeError, "expected a tuple of floats, long enough");
        return -1;
    }
    for (Py_ssize_t i = 0; i < n; i++) {
        out[i] = PyFloat_AsDouble(PyTuple_GET_ITEM(seq, i));
        if (out[i] == -1.0 && PyErr_Occurred())
            return -1;
    }
    return 0;
}

/* step(mem, cmd, state) -> (throttle, elevator, aileron, rudder, bank_cmd, pitch_cmd) */
static PyObject *step(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    if (nargs != 3 || !PyByteArray_Check(args[0]) ||
        PyByteArray_GET_SIZE(args[0]) < (Py_ssize_t)(SIZE * sizeof(double))) {
        PyErr_SetString(PyExc_TypeError, "step(mem: the kernel's bytearray, cmd, state)");
        return NULL;
    }
    double *m = (double *)PyByteArray_AS_STRING(args[0]);
    const double *a = m + OA;
    double cmd[N_CMD], s[N_STATE];
    if (doubles(args[1], cmd, N_CMD) < 0 || doubles(args[2], s, N_STATE) < 0)
        return NULL;
    double vt = s[4], v_down = s[8], phi = s[9], theta = s[10], psi = s[11];
    double p = s[12], q = s[13], r = s[14], beta = s[16], alt = s[3];
    double v = vt > 1.0 ? vt : 1.0;
    double sphi = sin(phi), cphi = cos(phi), ctheta = cos(theta);
    double cphi_lim = cphi > 0.2 ? cphi : 0.2;
    double g_over_v = a[A_G] / v;
    double sched = a[A_SCHED]; /* 0: no gain schedule */
    double throttle = pid(m, V, cmd[0], vt, a[A_THROTTLE], 0, 0.0, 0, 0.0);
    double bank_direct = cmd[4], bank_cmd, fs = 1.0;
    if (bank_direct == bank_direct) {
        double lim = a[A_BANK_LIM];
        bank_cmd = bank_direct < -lim ? -lim : bank_direct > lim ? lim : bank_direct;
    }
    else {
        double w_ff = cmd[3];
        double bank_ff = w_ff != 0.0 ? atan(v * w_ff / a[A_G]) : 0.0;
        double psi_err = py_mod(cmd[1] - psi + M_PI, a[A_TWO_PI]) - M_PI;
        if (sched != 0.0)
            psi_err *= v / sched;
        bank_cmd = pid(m, PSI, 0.0, 0.0, bank_ff, 1, psi_err, 0, 0.0);
    }
    double aileron;
    if (sched != 0.0) {
        fs = (sched / v) * (sched / v);
        aileron = pid(m, ROLL, bank_cmd, phi, a[A_AILERON], 1, (bank_cmd - phi) * fs, 1, p * fs);
    }
    else
        aileron = pid(m, ROLL, bank_cmd, phi, a[A_AILERON], 0, 0.0, 1, p);
    double e_r = r - g_over_v * sphi * ctheta;
    double r_washed = m[OW] = m[OW] + a[A_WASHOUT] * (e_r - m[OW]);
    double rudder;
    if (sched != 0.0)
        rudder = a[A_RUDDER] + fs * (-a[A_K_BETA] * beta + a[A_K_R] * (e_r - r_washed));
    else
        rudder = a[A_RUDDER] - a[A_K_BETA] * beta + a[A_K_R] * (e_r - r_washed);
    if (a[A_K_TURN] != 0.0)
        rudder += a[A_K_TURN] * g_over_v * sphi * ctheta * (sched != 0.0 ? fs : 1.0);
    rudder = rudder < -1.0 ? -1.0 : rudder > 1.0 ? 1.0 : rudder;
    double pitch_ff = a[A_THETA] + a[A_K_BANK] * (1.0 / cphi_lim - 1.0);
    double pitch_cmd = pid(m, ALT, cmd[2], alt, pitch_ff, 0, 0.0, 1, -v_down);
    double q_turn = g_over_v * sphi * sphi / cphi_lim * ctheta;
    double elevator;
    if (sched != 0.0)
        elevator = pid(m, PITCH, theta, pitch_cmd, a[A_ELEVATOR], 1, (theta - pitch_cmd) * fs, 1,
                       (q_turn - q) * fs);
    else
        elevator = pid(m, PITCH, theta, pitch_cmd, a[A_ELEVATOR], 0, 0.0, 1, q_turn - q);
    return Py_BuildValue("(dddddd)", throttle, elevator, aileron, rudder, bank_cmd, pitch_cmd);
}

static PyMethodDef methods[] = {
    {"step", (PyCFunction)(void (*)(void))step, METH_FASTCALL, "one autopilot period"},
    {NULL, NULL, 0, NULL},
};

static struct PyModuleDef module = {
    PyModuleDef_HEAD_INIT, "_apc", "The inner loops' arithmetic, compiled.", -1, methods,
};

PyMODINIT_FUNC PyInit__apc(void)
{
    PyObject *mod = PyModule_Create(&module);
    if (mod == NULL)
        return NULL;
    if (PyModule_AddIntConstant(mod, "SIZE", SIZE) || PyModule_AddIntConstant(mod, "OC", OC) ||
        PyModule_AddIntConstant(mod, "OS", OS) || PyModule_AddIntConstant(mod, "OA", OA) ||
        PyModule_AddIntConstant(mod, "OW", OW) || PyModule_AddIntConstant(mod, "N_C", N_C)) {
        Py_DECREF(mod);
        return NULL;
    }
    return mod;
}
