"""The one compiled part, the navigation EKF's arithmetic (``tracker/navigation/_ekfc.c``; why,
in its header): CPython's own C API only, built by the compiler Python's packages build with.
Everything else about the package is in pyproject.toml (setuptools reads both; its
pyproject ``ext-modules`` table is still experimental and warns)."""

from setuptools import Extension, setup

# optional: without a compiler the package still installs, and the EKF runs in Python
# (tracker.navigation.ekf_nav.ekf_block picks the kernel where it was built)
setup(
    ext_modules=[
        Extension("tracker.navigation._ekfc", ["tracker/navigation/_ekfc.c"], optional=True),
        # the inner loops' arithmetic (autopilot/_apc.c; without it the Python step runs)
        Extension("autopilot._apc", ["autopilot/_apc.c"], optional=True),
    ]
)
