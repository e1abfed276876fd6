schema_version: '1'
uid: FMEA-031
revision: 3
status: proposed
active: true
title: 'Controller computer and timing: Compiled control step differs from the verified law'
item: Controller computer and timing
function: Run the control law and the monitors every 1 ms
failure_mode: Compiled control step differs from the verified law
causes:
- Defect in the numba kernels (controllers/kernels) that the Python reference path does not have
- Compiler or machine-code cache fault (a stale or corrupted on-disk cache, a numba/llvmlite bug)
- A rare case wrongly taken by the compiled path instead of being handed back to the Python path
local_effect: Wrong joint torque command while the inputs are valid
next_higher_effect: The arm tracks a wrong path or the force loop misbehaves
end_effect: Unintended motion, excessive contact force or loss of position control
hazards:
- {uid: HZ-009, fingerprint: GEZ2lC6N22MXz20lo2YkUyMsDtFPlnNLTimOMEy95D8}
- {uid: HZ-011, fingerprint: q2yus8epktgiVlurlevGuJmoQkX3U7rmgNSeqsgyczo}
- {uid: HZ-001, fingerprint: yRyBXIcTnB-pZOyWFleuGIgnP4qiQJipSK4pa62ZA2Q}
detection_method: The monitors judge the measured result, not the law (tracking error, speeds, force,
  torque); they do not run compiled code (monitors/ is numpy and Python only)
prevention_controls:
- Property tests hold the compiled step to the Python path and to a plain NumPy reference over random
  state sequences, through singular, out-of-limit and contact-switching steps (tests/test_schemes/test_schemes_kernels.py,
  tests/test_schemes/test_schemes_reference.py)
- The compiled code only covers the common case; every rare case returns a status and the Python path
  computes the whole step
- The cache is keyed by the source file; FORCEGUARD_KERNELS=0 or use_compiled(False) runs the Python
  path only
detection_controls:
- {uid: SF-CART-ERROR, fingerprint: xYpNc4xu-e2s2VFz6J9lTmJQvYikFVpTfHsuHzcU8BE}
- {uid: SF-JOINT-SPEED, fingerprint: hhhyXwLjbqqUHcklEo5m_zeX6pSF9t6W61OMe2D1NxE}
- {uid: SF-CONTACT-FORCE, fingerprint: XCfPIDp4-Evx7MYrH-zzRdU0UU_G-C4Z3xPLfvxo3SY}
- {uid: SF-TORQUE-LIMIT, fingerprint: pNmRwrs5_twd5-uvTtOyXYQb0nCRhgKrRmrWt8du6-E}
faults: []
ratings:
  severity: 9
  occurrence: 2
  detection: 4
actions:
- Run the kernel property tests on every target machine and numba upgrade before release
action_owner: software lead
action_due: '2027-03-31'
action_status: open
systematic:
  measures:
  - 'ISO 13849-1:2023 §4.6: the safety-related software is specified by the safety-function and requirement
    records (hazards/), each requirement traced to its checks (forceguard trace)'
  - Modular code with one implementation of each monitor law; static checks on every change (ruff,
    mypy --strict, import-linter)
  - Black-box and property-based tests of the monitor laws and the guard (hypothesis), and hazard-trace
    checks that must fail with the monitor removed (forceguard trace --mutate)
  - The compiled control step is the one implementation; its interpreted form (numba py_func) is the
    test reference
  shown_by:
  - tests/test_schemes/test_schemes_kernels.py
