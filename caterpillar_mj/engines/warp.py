"""MJWarp engine: ``nworld`` worlds of one model on ``mujoco_warp`` (optional dependency).

:class:`WarpEngine` has the interface of :class:`caterpillar_mj.engines.Engine`: host (numpy,
float64) arrays with a leading world axis, read and written by the controller between calls
to :meth:`WarpEngine.step`. ``mujoco_warp.put_model`` takes the native-backend model as it
is (tendons, ``filterexact`` actuators, ``connect`` grips, plane contacts).

How it maps the interface onto MJWarp:

* **Host arrays are the truth.** Every :meth:`~WarpEngine.step` and :meth:`~WarpEngine.forward`
  first pushes the state fields of *all* worlds (and each world's solver warm start) to the device,
  runs there, then pulls the state and derived fields of the worlds it advanced. A write to a state
  field therefore takes effect at the next call.
* **Worlds outside ``ids`` do not advance**: MJWarp steps every world of its ``Data``, so all are
  stepped on the device, but only the worlds in ``ids`` are pulled back; the others keep their host
  state (and warm start) and are pushed over the device copy at the next call. A call costs the same
  for any ``ids``.
* **Derived fields**: ``mujoco_warp.step`` is ``forward`` then the integrator, like ``mj_step``, so
  after :meth:`~WarpEngine.step` the derived fields are those of the state before the last substep;
  after :meth:`~WarpEngine.forward` those of the current state.
* **Precision**: MJWarp computes in float32. The host arrays are float64; a value that went through
  the device is a float32 value (a float32 -> float64 -> float32 round trip is exact, so pushing
  back unchanged values adds no error). ``time`` is kept in float64 on the host (``timestep`` added
  once per substep, as ``mj_step`` does), not read from the device's float32 clock; ``ctrl``,
  ``mocap_pos`` and ``eq_active`` are inputs and are not read back. Measured from a 2 s crawling
  state over 1 s: sites and slide joints within 8e-7 m of MuJoCo C, hinge angles within 1.5e-4 rad
  (a leg contact that flickers every substep makes a short strut's two hinges chatter against each
  other in float32).
* **eq_active** is float on the host (1.0 on, 0.0 off) and bool on the device.
* **Failures**: after each call the advanced worlds are checked for a bad state (NaN, inf or
  ``|x| > 1e10`` in ``qpos``/``qvel``/``act``, the bound of ``mj_checkPos``/``mj_checkVel``) and for
  a contact or constraint buffer overflow (contacts are a pool shared by all worlds, so an overflow
  marks every world that was advanced). Such worlds raise
  :class:`~caterpillar_mj.engines.EngineError` and keep the state they had before the call; the
  other worlds advance.
* **Per-world model fields** (:meth:`~WarpEngine.set_model_field`, names as ``mujoco.batch``:
  ``geom_friction``, ``opt.timestep``): MJWarp's batchable model arrays (leading ``*`` dimension:
  ``geom_friction``, ``body_mass``, ``body_inertia``, ``actuator_gainprm``, ``actuator_biasprm``,
  ``*_invweight0``, ``opt.timestep`` ...) are replaced by ``(nworld, ...)`` arrays. A field MJWarp's
  ``Model`` lacks is unused by its physics (``dof_M0``) and is accepted; one it has without a
  per-world array raises ``NotImplementedError``. As with ``mujoco.batch``, nothing derived is
  recomputed: the caller passes consistent values (``BatchSimulation`` passes every field in which
  the worlds' compiled models differ).
* **Threads**: on Warp's CPU device each kernel runs on one thread.

On a CUDA device each distinct ``nstep`` is captured once as a CUDA graph (``graph=True``;
not yet run on a GPU: ``graph=False`` launches the kernels one by one).
"""

from __future__ import annotations

import dataclasses
from typing import Sequence

import mujoco
import numpy as np

from . import DERIVED_FIELDS, STATE_FIELDS, EngineError

#: ``mj_checkPos``'s bound on a state value (``mjMAXVAL``).
_MAXVAL = 1e10


def _import_warp():
    try:
        import mujoco_warp
        import warp
    except ImportError as exc:   # pragma: no cover - exercised only without the extra
        raise ImportError(
            "the MJWarp engine needs the optional dependency mujoco-warp "
            "(pip install 'caterpillar-mj[warp]')") from exc
    return warp, mujoco_warp


def _bound_nconmax(model: mujoco.MjModel) -> int:
    """Contacts one world can have at most (each colliding geom pair, up to 4 contacts each). Used
    only to size MJWarp's contact buffers: a pair is counted when the two geoms' contype and
    conaffinity match and they are on different bodies (an over-estimate of the filter)."""
    ct, ca = model.geom_contype, model.geom_conaffinity
    hit = ((ct[:, None] & ca[None, :]) | (ca[:, None] & ct[None, :])) != 0
    hit &= model.geom_bodyid[:, None] != model.geom_bodyid[None, :]
    npair = int(np.triu(hit, 1).sum()) + int(model.npair)
    return 4 * npair


def _bound_njmax(model: mujoco.MjModel, nconmax: int) -> int:
    """Constraint rows one world can have at most, given ``nconmax`` contacts."""
    eq_rows = {int(mujoco.mjtEq.mjEQ_CONNECT): 3, int(mujoco.mjtEq.mjEQ_WELD): 6}
    rows = sum(eq_rows.get(int(t), 1) for t in model.eq_type)
    condim = int(max(model.geom_condim.max(initial=1), model.pair_dim.max(initial=1)))
    per_contact = 2 * (condim - 1) if model.opt.cone == mujoco.mjtCone.mjCONE_PYRAMIDAL else condim
    rows += nconmax * max(per_contact, 1)
    rows += int(model.jnt_limited.sum()) + int(model.tendon_limited.sum())
    rows += int((model.dof_frictionloss > 0).sum()) + int((model.tendon_frictionloss > 0).sum())
    return rows


class WarpEngine:
    """``nworld`` worlds of one model on MJWarp (``mujoco_warp``), host arrays float64.

    Args:
        model: the compiled model (native backend; no Python physics callbacks).
        nworld: number of worlds (>= 1).
        device: Warp device (``"cpu"``, ``"cuda:0"``; None: Warp's default device).
        data: initial state of every world (None: the model's reset state, ``mj_resetData``).
        nconmax: contacts per world the buffers hold (None: a bound from the model's geom
            filters, at least MJWarp's default).
        njmax: constraint rows per world (None: a bound from ``nconmax``, the equalities,
            limits and friction losses).
        graph: on a CUDA device, capture each distinct ``nstep`` as a CUDA graph.
    """

    def __init__(self, model: mujoco.MjModel, nworld: int, device: str | None = None,
                 data: mujoco.MjData | None = None, nconmax: int | None = None,
                 njmax: int | None = None, graph: bool = True):
        wp, mjw = _import_warp()
        if int(nworld) < 1:
            raise ValueError(f"nworld must be >= 1, got {nworld}")
        self._wp, self._mjw = wp, mjw
        self.nworld = int(nworld)
        self.model = model
        # Warp prints a line per kernel module it loads at the INFO level: keep warnings only.
        wp.config.log_level = max(wp.config.log_level, wp.LOG_WARNING)
        wp.init()
        self.device = wp.get_device(device)
        if data is None:
            data = mujoco.MjData(model)
            mujoco.mj_resetData(model, data)
        nconmax = int(nconmax) if nconmax is not None else max(
            _bound_nconmax(model), mjw._src.io._default_nconmax(model, data))
        njmax = int(njmax) if njmax is not None else max(
            _bound_njmax(model, nconmax), mjw._src.io._default_njmax(model, data))
        self.nconmax, self.njmax = nconmax, njmax
        with wp.ScopedDevice(self.device):
            self._m = mjw.put_model(model)
            self._m.opt.warn_overflow = 0      # overflows are checked per call, not printed
            self._d = mjw.put_data(model, data, nworld=self.nworld, nconmax=nconmax, njmax=njmax)
        self._graphs: dict[int, object] = {}
        self._model_arrays: dict[str, object] = {}   # the shared arrays of put_model
        #: Model fields set per world that MJWarp does not use (see :meth:`set_model_field`).
        self.unused_model_fields: set[str] = set()
        self._use_graph = bool(graph) and self.device.is_cuda
        self._timestep = np.full(self.nworld, float(model.opt.timestep))

        n = self.nworld
        self._fields: dict[str, np.ndarray] = {
            "time": np.full(n, float(data.time)),
            "qpos": np.tile(data.qpos, (n, 1)),
            "qvel": np.tile(data.qvel, (n, 1)),
            "act": np.tile(data.act, (n, 1)),
            "ctrl": np.tile(data.ctrl, (n, 1)),
            "mocap_pos": np.tile(data.mocap_pos, (n, 1, 1)),
            "eq_active": np.tile(data.eq_active.astype(np.float64), (n, 1)),
        }
        # Hidden state: the solver's warm start, kept per world like the state fields.
        self._warmstart = np.tile(data.qacc_warmstart.astype(np.float32), (n, 1))
        for name in DERIVED_FIELDS:   # those of ``data`` as given, until the first call
            self._fields[name] = np.tile(getattr(data, name).astype(np.float64),
                                         (n,) + (1,) * getattr(data, name).ndim)

    # -- the Engine interface -------------------------------------------------------------

    def field(self, name: str) -> np.ndarray:
        """Live ``(nworld, ...)`` float64 host array of the MjData field ``name``."""
        try:
            return self._fields[name]
        except KeyError:
            raise KeyError(f"field {name!r}: allowed {STATE_FIELDS + DERIVED_FIELDS}") from None

    def set_model_field(self, name: str, values: np.ndarray) -> None:
        """Per-world values ``(nworld, ...)`` of the MjModel field ``name``.

        ``name`` as ``mujoco.batch`` spells it (``geom_friction``, ``opt.timestep``; also
        ``opt_timestep``). A field that MJWarp's ``Model`` does not have is not used by its
        physics (e.g. ``dof_M0``): it is accepted and listed in :attr:`unused_model_fields`.

        Raises:
            NotImplementedError: MJWarp has the field but no per-world (batched) array for it,
                or holds it in another layout than ``MjModel``.
            ValueError: ``values`` is not of shape ``(nworld,) + model.<name>.shape``.
        """
        wp = self._wp
        is_opt = name.startswith(("opt.", "opt_"))
        attr = name[4:] if is_opt else name
        owner = self._m.opt if is_opt else self._m
        host = getattr(self.model.opt if is_opt else self.model, attr, None)
        if host is None:
            raise ValueError(f"model field {name!r}: MjModel has no such field")
        shape = (self.nworld,) + np.shape(host)
        values = np.asarray(values)
        if values.shape != shape:
            raise ValueError(f"model field {name!r}: values of shape {values.shape}, expected {shape}")
        if not any(f.name == attr for f in dataclasses.fields(owner)):
            self.unused_model_fields.add(name)
            return
        if not self._batchable(owner, attr):
            raise NotImplementedError(
                f"model field {name!r} has no per-world array in mujoco_warp (batchable: the "
                f"Model fields whose array spec leads with '*', e.g. geom_friction, body_mass, "
                f"actuator_gainprm, actuator_biasprm, opt.timestep)")
        key = ("opt." if is_opt else "") + attr
        original = self._model_arrays.setdefault(key, getattr(owner, attr))
        dtype = original.numpy().dtype
        same_layout = original.size * max(1, int(np.prod(self._dtype_shape(original.dtype)))) \
            == np.size(host) * original.shape[0] and np.allclose(
                original.numpy()[0].reshape(-1), np.asarray(host, dtype=dtype).reshape(-1),
                rtol=1e-6, atol=0.0)
        if not same_layout:
            raise NotImplementedError(
                f"model field {name!r}: mujoco_warp holds it in another layout than MjModel")
        new = wp.array(values.astype(dtype).reshape(
            (self.nworld,) + tuple(original.shape[1:]) + self._dtype_shape(original.dtype)),
            dtype=original.dtype, device=self.device)
        setattr(owner, attr, new)
        if key == "opt.timestep":
            self._timestep = values.astype(np.float64).copy()
        self._graphs.clear()

    def reset(self, ids: np.ndarray | Sequence[int] | None = None) -> None:
        """Worlds ``ids`` (all if None) to the model's reset state (``mj_resetData``), warm
        starts zeroed."""
        ids = self._ids(ids)
        data = mujoco.MjData(self.model)
        mujoco.mj_resetData(self.model, data)
        for name in STATE_FIELDS:
            self._fields[name][ids] = getattr(data, name)
        self._warmstart[ids] = 0.0

    def step(self, ids: np.ndarray | Sequence[int] | None, nstep: int) -> None:
        """Advance worlds ``ids`` (all if None) by ``nstep`` substeps (``mujoco_warp.step``).

        Raises:
            EngineError: worlds with a bad state or a buffer overflow (they keep their state
                from before the call; the others advance).
        """
        ids = self._ids(ids)
        nstep = int(nstep)
        if nstep < 0:
            raise ValueError(f"nstep must be >= 0, got {nstep}")
        if nstep == 0 or ids.size == 0:
            return
        self._push()
        self._d.overflow.zero_()
        self._run_steps(nstep)
        self._pull(ids, advanced_time=nstep)

    def forward(self, ids: np.ndarray | Sequence[int] | None = None) -> None:
        """``mujoco_warp.forward`` of worlds ``ids``: their derived fields of the current state."""
        ids = self._ids(ids)
        if ids.size == 0:
            return
        self._push()
        with self._wp.ScopedDevice(self.device):
            self._mjw.forward(self._m, self._d)
        self._pull_derived(ids)

    # -- extras ---------------------------------------------------------------------------

    def get_data(self, world: int) -> mujoco.MjData:
        """A new ``MjData`` holding world ``world``'s state, ``mj_forward`` applied (rendering)."""
        data = mujoco.MjData(self.model)
        w = int(world)
        for name in STATE_FIELDS[1:]:   # all but time
            value = self._fields[name][w]
            getattr(data, name)[...] = value if name != "eq_active" else value != 0
        data.time = float(self._fields["time"][w])
        mujoco.mj_forward(self.model, data)
        return data

    # -- internals ------------------------------------------------------------------------

    @staticmethod
    def _batchable(owner, attr: str) -> bool:
        for f in dataclasses.fields(owner):
            if f.name == attr:
                shape = getattr(f.type, "shape", ())
                return bool(shape) and shape[0] == "*"
        return False

    def _dtype_shape(self, dtype) -> tuple[int, ...]:
        shape = getattr(dtype, "_shape_", None)
        return tuple(shape) if shape else ()

    def _ids(self, ids) -> np.ndarray:
        if ids is None:
            return np.arange(self.nworld)
        ids = np.unique(np.asarray(ids, dtype=np.int64).reshape(-1))
        if ids.size and (ids[0] < 0 or ids[-1] >= self.nworld):
            raise ValueError(f"ids: world ids in [0, {self.nworld - 1}], got {ids.tolist()}")
        return ids

    def _device_field(self, name: str):
        return getattr(self._d, name)

    def _push(self) -> None:
        """Host state (all worlds) and warm starts -> device."""
        f, d = self._fields, self._d
        for name in ("qpos", "qvel", "act", "ctrl"):
            if f[name].shape[1]:
                getattr(d, name).assign(f[name].astype(np.float32))
        if f["mocap_pos"].shape[1]:
            d.mocap_pos.assign(f["mocap_pos"].astype(np.float32))
        if f["eq_active"].shape[1]:
            d.eq_active.assign(f["eq_active"] != 0)
        d.time.assign(f["time"].astype(np.float32))
        if self._warmstart.shape[1]:
            d.qacc_warmstart.assign(self._warmstart)

    def _run_steps(self, nstep: int) -> None:
        wp, mjw = self._wp, self._mjw
        with wp.ScopedDevice(self.device):
            if not self._use_graph:
                for _ in range(nstep):
                    mjw.step(self._m, self._d)
                return
            graph = self._graphs.get(nstep)
            if graph is None:
                # Kernels are built on first use: load them outside the capture, then restore.
                mjw.step(self._m, self._d)
                self._push()
                with wp.ScopedCapture(device=self.device) as capture:
                    for _ in range(nstep):
                        mjw.step(self._m, self._d)
                graph = self._graphs[nstep] = capture.graph
                self._push()
            wp.capture_launch(graph)

    def _pull(self, ids: np.ndarray, advanced_time: int) -> None:
        """Device -> host for worlds ``ids`` that ended well; raise for the others."""
        d, f = self._d, self._fields
        state = {name: getattr(d, name).numpy()[ids].astype(np.float64)
                 for name in ("qpos", "qvel", "act")}
        bad = np.zeros(ids.size, dtype=bool)
        for name in ("qpos", "qvel", "act"):
            x = state[name]
            bad |= ~np.all(np.isfinite(x) & (np.abs(x) <= _MAXVAL), axis=1)
        overflow = d.overflow.numpy()[ids] & self._overflow_mask()
        bad |= overflow != 0
        ok = ids[~bad]
        sel = ~bad
        for name, x in state.items():
            f[name][ok] = x[sel]
        self._warmstart[ok] = d.qacc_warmstart.numpy()[ok]
        for _ in range(advanced_time):
            f["time"][ok] += self._timestep[ok]
        self._pull_derived(ok)
        if bad.any():
            messages = []
            for i, o in zip(ids[bad], overflow[bad]):
                messages.append(f"buffer overflow (mujoco_warp OverflowType {int(o)})" if o
                                else "bad state (NaN, inf or |x| > 1e10 in qpos/qvel/act)")
            raise EngineError(ids[bad], messages)

    def _overflow_mask(self) -> int:
        t = self._mjw._src.types.OverflowType
        return int(t.NEFC | t.NJMAX_NNZ | t.BROADPHASE | t.NARROWPHASE | t.CCD | t.NVMAX)

    def _pull_derived(self, ids: np.ndarray) -> None:
        if ids.size == 0:
            return
        for name in DERIVED_FIELDS:
            host = self._fields[name]
            if name == "xmat" and not hasattr(self._d, "xmat"):
                # mujoco-warp >= 4.2 keeps body orientations as quaternions only
                src = _quat_to_mat(self._d.xquat.numpy()[ids])
            else:
                src = self._device_field(name).numpy()[ids]
            host[ids] = src.reshape((ids.size,) + host.shape[1:])


def _quat_to_mat(q: np.ndarray) -> np.ndarray:
    """Rotation matrices (..., 9), row-major as MuJoCo's ``xmat``, of unit quaternions
    (..., 4) in MuJoCo's (w, x, y, z) order."""
    q = np.asarray(q, dtype=float)
    w, x, y, z = np.moveaxis(q, -1, 0)
    return np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                     2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                     2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1)
