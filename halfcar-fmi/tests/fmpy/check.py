"""Runs an FMU of a halfcar vehicle through FMPy (a real importer), for the Rust tests.

    python check.py FMU TAUS T_END STEP_T [HEIGHT [CONTACT]]

TAUS: the wheels' delays behind the front wheel, s, comma-separated; the road is a step fed as
inputs, zr_i(t) = HEIGHT (default 0.1 m, the paper's) for t >= STEP_T + tau_i. CONTACT, if
given, is the start value of the Enumeration parameter `contact` (0 unilateral, 1 linear) in
both runs. Prints one JSON object:
validation (fmpy.validation.validate_fmu's problems), cs and me (the response on the 1 ms grid
from Co-Simulation, communication points on the grid and on the wheel times, and from Model
Exchange, CVode at rtol 1e-10), rollback (the largest difference after fmi2SetFMUstate and
the same step again), refused (what the logger said to a call the FMU must refuse),
missing_symbols (functions of FMPy's fmi2FunctionTypes.h the library lacks). The Rust
test compares the responses with halfcar's own; this script judges nothing itself.
"""
import ctypes
import json
import sys

import numpy as np
import fmpy
from fmpy import read_model_description, extract, simulate_fmu
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
from fmpy.fmi2 import fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE
from fmpy.validation import validate_fmu

DT = 1e-3

fmu_path, taus, t_end, t_step = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
HEIGHT = float(sys.argv[5]) if len(sys.argv) > 5 else 0.1
CONTACT = int(sys.argv[6]) if len(sys.argv) > 6 else None
taus = [float(t) for t in taus.split(",")]
n = len(taus)
md = read_model_description(fmu_path)
vr = {v.name: v.valueReference for v in md.modelVariables}
names = ["bounce", "pitch"] + [f"{p}{i}" for p in ("zw", "defl", "ftyre") for i in range(1, n + 1)]
names += ["bounce_accel", "pitch_accel"]
inputs = [vr[f"zr{i}"] for i in range(1, n + 1)]
outputs = [vr[k] for k in names]
events = [t_step + tau for tau in taus]
steps = int(round(t_end / DT))

messages = []


def log(env, instance, status, category, message):
    # FMPy's Python logger type is not variadic: it sees the format, which the FMU makes the
    # message itself (with any % doubled).
    messages.append(message.decode() if message else "")


def road(t):
    return [HEIGHT if t >= e else 0.0 for e in events]


def cosim():
    unzipdir = extract(fmu_path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="cs")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    if CONTACT is not None:
        s.setInteger([vr["contact"]], [CONTACT])
    s.setReal(inputs, road(0.0))
    s.enterInitializationMode()
    s.exitInitializationMode()
    # Communication points: the 1 ms grid and the times the wheels meet the step.
    grid = [k * DT for k in range(steps + 1)]
    points = sorted(set(grid) | {e for e in events if 0 < e < t_end})
    rows = [[0.0] + s.getReal(outputs)]
    rollback = 0.0
    for a, b in zip(points, points[1:]):
        s.setReal(inputs, road(a))
        if rollback == 0.0 and a >= 2.0:
            # Save, step, go back, step again: the same numbers.
            state = s.getFMUstate()
            s.doStep(a, b - a)
            first = s.getReal(outputs)
            s.setFMUstate(state)
            s.freeFMUstate(state)
            s.doStep(a, b - a)
            again = s.getReal(outputs)
            rollback = max(abs(x - y) for x, y in zip(first, again)) or -1.0
        else:
            s.doStep(a, b - a)
        # The road at the new point, as an importer sets it before reading the outputs: a
        # wheel on the step at that instant sees it (the right limit, as `simulate` reports).
        s.setReal(inputs, road(b))
        k = round(b / DT)
        if abs(b - k * DT) < 1e-12:
            rows.append([b] + s.getReal(outputs))
    s.terminate()
    s.freeInstance()
    return rows, max(rollback, 0.0)


def model_exchange():
    times = [0.0]
    values = [road(0.0)]
    for e in sorted(events):
        times += [e, e]
        values += [road(e - 1e-9), road(e)]
    times.append(t_end)
    values.append(road(t_end))
    dtype = [("time", np.float64)] + [(f"zr{i}", np.float64) for i in range(1, n + 1)]
    signals = np.array([tuple([t] + v) for t, v in zip(times, values)], dtype=dtype)
    result = simulate_fmu(fmu_path, fmi_type="ModelExchange", start_time=0.0, stop_time=t_end,
                          output_interval=DT, input=signals, output=names, solver="CVode",
                          relative_tolerance=1e-10,
                          start_values={} if CONTACT is None else {"contact": CONTACT})
    # At an input event FMPy records the instant twice (before, after): keep the last, the
    # right limit, as `simulate` reports it.
    rows = {}
    for r in result:
        t = float(r["time"])
        k = round(t / DT)
        if abs(t - k * DT) < 1e-9:
            rows[k] = [k * DT] + [float(r[name]) for name in names]
    return [rows[k] for k in sorted(rows)]


def refused():
    """A state is not an input: fmi2SetReal must refuse it, and say why through the logger."""
    unzipdir = extract(fmu_path)
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="refuse")
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(log)
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(lambda n, size: None)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(lambda p: None)
    s.instantiate(callbacks=cb)
    status = None
    try:
        s.setReal([vr["bounce"]], [1.0])
    except Exception as e:  # FMPy raises on fmi2Error
        status = str(e)
    try:
        s.fmi2SerializedFMUstateSize(s.component, None, ctypes.byref(ctypes.c_size_t()))
    except Exception as e:
        status = (status or "") + " | " + str(e)
    s.freeInstance()
    return {"status": status, "messages": messages}


def missing_symbols():
    """Every function of the FMI 2.0 header that FMPy ships (fmi2FunctionTypes.h declares one
    `fmi2<Name>TYPE` per function) that the FMU's library does not export."""
    import os
    import re
    header = os.path.join(os.path.dirname(fmpy.__file__), "c-code", "fmi2FunctionTypes.h")
    names = sorted(set(re.findall(r"\b(fmi2\w+)TYPE\b", open(header).read())))
    lib = ctypes.CDLL(os.path.join(extract(fmu_path), "binaries", "linux64",
                                   md.coSimulation.modelIdentifier + ".so"))
    assert len(names) == 44, names  # the FMI 2.0 function set
    return [n for n in names if not hasattr(lib, n)]


cs_rows, rollback = cosim()
print(json.dumps({
    "fmpy": fmpy.__version__,
    "validation": validate_fmu(fmu_path),
    "names": names,
    "variables": [(v.name, v.causality, v.variability, v.unit, v.start) for v in md.modelVariables],
    "cs": cs_rows,
    "me": model_exchange(),
    "rollback": rollback,
    "missing_symbols": missing_symbols(),
    "refused": refused(),
}))
