"""Compiled (numba) kernels of the control step's hot path.

Imported lazily by the robot model and the schemes (``import controllers`` stays cheap and
loads no numba). Each scheme's step is written once, here (:mod:`.scheme_kernels`, with the
laws and the inner PD in :mod:`.servo_kernel`); its interpreted form (numba's ``py_func``) is
the tests' reference. What compiled code cannot do — a pseudo-inverse, the IK of a singular or
out-of-limit pose — it asks the caller for with a status and is called again with the answer.
The Puma-type closed-form IK (:mod:`.ik_kernel`, every solution and the nearest) is the one
implementation of that solver.
"""
