"""Steps a pide controller from Python through its C interface built as a shared
library, with nothing beyond the standard library (ctypes, re).

    pide_generate_gains(plant_gains CONFIG plant.conf C_API C_PREFIX plant SHARED)
    python3 step_controller.py build/libplant_gains_c.so build/plant_gains_gains/include/plant.h [steps]

The sizes and the scalar type come from the C header's macros (PLANT_SENSOR_COUNT,
PLANT_INSTANCE_BYTES, PLANT_SCALAR_IS_DOUBLE, ...; the prefix is the header's file
name). Each step feeds samples[j] = 0.01 * ((j + k) % 7) and prints the input it
returns ("%.9g"); the last line gives the status flags and the taps per step.
"""
import ctypes
import os
import re
import sys


def header_macros(path, prefix):
    """The integer and string macros <PREFIX>_NAME of a generated C header, by NAME."""
    pattern = r"#define " + prefix.upper() + r"_(\w+) (\S+)"
    return {name: value.rstrip("u") for name, value in re.findall(pattern, open(path).read())}


def c_function(library, name, result, arguments):
    """The library's function `name` with its C signature."""
    function = getattr(library, name)
    function.restype = result
    function.argtypes = arguments
    return function


class StepStatus(ctypes.Structure):
    _fields_ = [(name, ctypes.c_uint32) for name in
                ("flags", "bad_samples", "consecutive_bad_outlet", "total_bad_samples", "total_safe_steps")]


def main(library_path, header_path, steps):
    prefix = os.path.splitext(os.path.basename(header_path))[0]
    macros = header_macros(header_path, prefix)
    scalar = ctypes.c_double if macros["SCALAR_IS_DOUBLE"] == "1" else ctypes.c_float
    sensors = int(macros["SENSOR_COUNT"])
    library = ctypes.CDLL(library_path)
    init = c_function(library, prefix + "_init", None, [ctypes.c_void_p])
    step = c_function(library, prefix + "_step", scalar, [ctypes.c_void_p, ctypes.POINTER(scalar)])
    status = c_function(library, prefix + "_status", StepStatus, [ctypes.c_void_p])

    # The instance: PLANT_INSTANCE_BYTES of storage, aligned for doubles and pointers (ctypes buffers are).
    instance = (ctypes.c_double * ((int(macros["INSTANCE_BYTES"]) + 7) // 8))()
    init(instance)
    samples = (scalar * sensors)()
    for k in range(steps):
        for j in range(sensors):
            samples[j] = 0.01 * ((j + k) % 7)
        print("%.9g" % step(instance, samples))
    print("flags %d taps %s" % (status(instance).flags, macros["TAP_COUNT"]))


if __name__ == "__main__":
    if len(sys.argv) not in (3, 4):
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2], int(sys.argv[3]) if len(sys.argv) == 4 else 20)
