"""Compiled (numba) kernels of the control step's hot path.

Imported lazily by the robot model and the schemes (``import controllers`` stays cheap and
loads no numba). Each kernel covers the common case of a Python function and says when the
Python path must take over (a status code), so the Python code stays the reference and the
general path; the tests check that both agree.
"""
