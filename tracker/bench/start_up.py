"""The bench's start-up figure: process start to the first simulated step, in a fresh
interpreter (imports, the scenario's load, the airframe's load and trim, one aircraft step),
split into its phases. The imports of the modules that the load and the build import when they
need them (the autopilot profile's, the plant's) count in those phases.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path


def first_step(scenario: Path) -> dict:
    """Wall time from process start to the first simulated step of ``scenario`` (a fresh
    interpreter), and where it goes: the interpreter's own start, the imports of the builder
    and the loader, the scenario's load (validation, the autopilot profile) and the build (the
    plant's modules, the airframe, the trim) with the step; and whether the package's bytecode
    was cached (else each of its modules is compiled from source at every start, as under
    PYTHONDONTWRITEBYTECODE with no ``__pycache__``; an installed wheel has it)."""
    code = (
        "import time, sys; t0 = float(sys.argv[1]); t1 = time.time()\n"
        "from tracker.sim.build import build\n"
        "from tracker.sim.scenario import load_scenario\n"
        "t2 = time.time()\n"
        f"s = load_scenario({str(scenario)!r})\n"
        "t3 = time.time()\n"
        "b = build(s)\n"
        "from tracker.messages import AutopilotCommand as C\n"
        "b.aircraft.step(C(25.0, 0.0, 300.0))\n"
        "t4 = time.time()\n"
        "import importlib.util, os, tracker.sim.build as m\n"
        "cached = os.path.exists(importlib.util.cache_from_source(m.__file__))\n"
        "print(t4 - t0, t1 - t0, t2 - t1, t3 - t2, t4 - t3, int(cached))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, repr(time.time())], capture_output=True, text=True, check=True
    )
    total, interpreter, imports, load, build, cached = out.stdout.split()
    return {
        "start_to_first_step_s": float(total),
        "first_step_phases_s": {
            "interpreter": float(interpreter),
            "imports": float(imports),
            "load": float(load),
            "build_and_step": float(build),
        },
        "first_step_bytecode_cached": cached == "1",
    }


def text(res: dict) -> str:
    """The bench's line: the total, its phases, the bytecode."""
    p = res["first_step_phases_s"]
    bytecode = "cached" if res["first_step_bytecode_cached"] else "compiled at start"
    return (
        f"{res['start_to_first_step_s']:.2f} s (interpreter {p['interpreter']:.2f}, imports "
        f"{p['imports']:.2f}, load {p['load']:.2f}, build + step {p['build_and_step']:.2f}; "
        f"the package's bytecode {bytecode})"
    )
