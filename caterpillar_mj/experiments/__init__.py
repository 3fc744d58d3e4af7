"""One-segment experiments of thesis chapter 6 and section 8.3, measured beside the analytic results.

Each experiment builds a one-segment caterpillar without gravity whose posterior bar
(``bar_0``) is held, whose feet cannot touch the terrain and whose grips are released,
applies a load at the anterior bar's centre of mass (the strut joint) and compares the
settled shape and forces with :mod:`caterpillar_mj.geometry`:

========================  ====================================================  ================
experiment                what is checked                                       thesis
========================  ====================================================  ================
``equilibrium``           no load: L_k = L0k, T_k = F_s0/2, M = 0               eqs. 6.12-6.14
``axial``                 compression F: s = L0 - F/(2K), T = (F_s0 - F)/2      eq. 6.15, Fig. 6.15a
``bending-torque``        torque M: theta = asin(2M/(K b^2)), s = L0             eq. 6.16, Fig. 6.15b
``bending-force``         force F normal to the strut: theta ~ F L0/(K b^2)      eq. 6.17, Fig. 6.15c
``tetanic``               isometric force rise at L0r after a 0 -> 1 step        Fig. 8.4, Table 8.2
========================  ====================================================  ================

The softness experiments also load a second segment to 1.25 x the analytic load limit
and report whether a cable went slack there (``overload_slack``, thesis 6.3.2: "beyond
that maximum, at least one cable becomes loose").

Sign conventions (docs/equations.md sections 1, 5): theta > 0 when the top cable is the
longer; a bending torque M > 0 turns the anterior bar about +y (its top towards +x) and
slackens the bottom cable beyond the limit; an axial force F > 0 compresses the segment
(pushes the anterior bar towards -x); a bending force F > 0 pushes the anterior bar
"down", along the strut direction turned by -90 degrees in the x-z plane, and bends the
segment to theta > 0 (like the free end of a loaded cantilever).

How the rig holds a bar: :class:`caterpillar_mj.views.ModelIndex` requires the root
joints of ``bar_0`` and the strut joints, so they cannot be deleted from the spec. The rig
instead gives the root joints an armature of ``HOLD_ARMATURE`` (1e3 kg, kg m^2): under the
loads used here (< 0.2 N) the posterior bar then tilts less than 1e-6 rad and accelerates
less than 2e-4 m/s^2, which leaves the segment's shape unchanged (a rigid drift). The
isometric test also gives the strut joints ``ISOMETRIC_ARMATURE``. Measured on this model:
soft equality holds (``weld`` or ``joint``) let the lightly damped shear mode (damping ratio
~0.02) self-excite at the 0.5 ms step, and armatures above ~1e5 kg on the root joints make
the lowered legs chatter on their joint limits; both corrupt the measurement.

Loads: the axial load keeps its direction (a dead load along the rest direction of the
strut); a follower compression is non-conservative and, with the default K_M, makes the
shear mode flutter. The bending force follows the strut (always normal to it).

Results are :class:`ExperimentResult` objects; :func:`cli_segment` prints them for the
``caterpillar-mj segment`` command.
"""

from __future__ import annotations

from .rig import (HOLD_ARMATURE, HOLD_S, ISOMETRIC_ARMATURE, RAMP_S, SLACK_FRACTION, Sample,
                  SegmentRig, axial_load, is_slack, lateral_load, normal_load,
                  ramp, segment_config, torque_load, went_slack)
from .results import ExperimentResult, format_table, write_json
from .statics import (BENDING_FORCE_FRACTION, LOAD_FRACTION, OVERLOAD_FACTOR, axial, bending_force,
                      bending_torque, equilibrium)
from .tetanus import TETANUS_S, THESIS_T50_S, THESIS_T80_S, tetanic, tetanic_times_s
from .cli import EXPERIMENTS, RUNNERS, cli_segment, run_experiment

__all__ = ["EXPERIMENTS", "ExperimentResult", "SegmentRig", "Sample", "axial", "bending_force",
           "bending_torque", "cli_segment", "equilibrium", "format_table", "is_slack",
           "run_experiment", "segment_config", "tetanic", "tetanic_times_s", "write_json"]
