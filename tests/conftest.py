import os

os.environ.setdefault("MPLBACKEND", "Agg")

# Import the package before any test module imports mujoco: caterpillar_mj.gl picks the
# headless OpenGL backend (MUJOCO_GL=egl, osmesa fallback), which only works before mujoco
# is first imported.
import caterpillar_mj  # noqa: E402,F401
