"""Pick MuJoCo's OpenGL backend before mujoco is imported (headless by default).

``MUJOCO_GL`` is read when mujoco is first imported, so this module runs first from
``caterpillar_mj/__init__.py``. Default: ``egl`` (GPU, or Mesa's software renderer
llvmpipe where there is no GPU). A user's own ``MUJOCO_GL`` is respected.
"""

import os

os.environ.setdefault("MUJOCO_GL", "egl")
