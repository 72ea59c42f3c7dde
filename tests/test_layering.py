"""Who may import whom (DESIGN.md): checked on a fresh interpreter."""

from __future__ import annotations

import subprocess
import sys

import pytest

CASES = [
    # (module imported, modules that must not be loaded by it)
    (
        "mirosot_sim.physics",
        [
            "mirosot_sim.referee",
            "mirosot_sim.team",
            "mirosot_sim.match",
            "mirosot_sim.render",
            "mirosot_sim.cli",
            "mirosot_sim.envs",
            "gymnasium",
            "pygame",
            "planners",
        ],
    ),
    (
        "mirosot_sim.referee",
        [
            "mirosot_sim.team",
            "mirosot_sim.match",
            "mirosot_sim.render",
            "mirosot_sim.cli",
            "mirosot_sim.envs",
            "gymnasium",
            "pygame",
            "planners",
        ],
    ),
    (
        "mirosot_sim.team",
        [
            "mirosot_sim.referee",
            "mirosot_sim.match",
            "mirosot_sim.render",
            "mirosot_sim.cli",
            "mirosot_sim.envs",
            "gymnasium",
            "pygame",
        ],
    ),
    # the camera model: numpy and the configs, nothing a team or the physics engine is
    (
        "mirosot_sim.vision",
        [
            "pymunk",
            "mirosot_sim.physics",
            "mirosot_sim.referee",
            "mirosot_sim.team",
            "mirosot_sim.match",
            "mirosot_sim.render",
            "mirosot_sim.cli",
            "mirosot_sim.envs",
            "gymnasium",
            "pygame",
            "planners",
        ],
    ),
    (
        "mirosot_sim.match",
        ["mirosot_sim.render", "mirosot_sim.cli", "mirosot_sim.envs", "gymnasium", "pygame"],
    ),
    # what a viewer draws: snapshots only
    (
        "mirosot_sim.frame",
        [
            "pymunk",
            "pygame",
            "mirosot_sim.physics",
            "mirosot_sim.referee",
            "mirosot_sim.team",
            "mirosot_sim.match",
            "mirosot_sim.cli",
            "mirosot_sim.envs",
            "gymnasium",
        ],
    ),
    # rendering reads snapshots and never touches pymunk
    (
        "mirosot_sim.render",
        [
            "pymunk",
            "mirosot_sim.physics",
            "mirosot_sim.referee",
            "mirosot_sim.team",
            "mirosot_sim.match",
            "mirosot_sim.cli",
            "mirosot_sim.envs",
            "gymnasium",
            "planners",
        ],
    ),
    # a replay reads anywhere: numpy alone
    (
        "mirosot_sim.replay",
        [
            "pymunk",
            "pygame",
            "mirosot_sim.physics",
            "mirosot_sim.referee",
            "mirosot_sim.team",
            "mirosot_sim.match",
            "mirosot_sim.render",
            "mirosot_sim.cli",
            "gymnasium",
            "planners",
        ],
    ),
    # the envs: gymnasium, never the CLI; pettingzoo only for the parallel env, and the
    # renderer (pygame) only when a render mode asks for it
    ("mirosot_sim.envs", ["mirosot_sim.cli", "pettingzoo", "pygame", "stable_baselines3"]),
    ("mirosot_sim.envs.parallel", ["mirosot_sim.cli", "pygame"]),
    # batch comparison: no CLI; Ray only for its backend, matplotlib only for the figures
    (
        "mirosot_sim.batch.engine",
        ["mirosot_sim.cli", "mirosot_sim.render", "pygame", "ray", "matplotlib"],
    ),
    ("mirosot_sim.scenarios.suites", ["mirosot_sim.cli", "mirosot_sim.batch", "ray"]),
]


@pytest.mark.parametrize("module,forbidden", CASES, ids=[c[0] for c in CASES])
def test_import_layering(module, forbidden):
    code = (
        "import sys, importlib\n"
        f"importlib.import_module({module!r})\n"
        "print('\\n'.join(sorted(sys.modules)))\n"
    )
    # import the submodule without running mirosot_sim/__init__'s convenience imports
    code = (
        "import sys, types, importlib.util, pathlib\n"
        + (
            "spec = importlib.util.find_spec('mirosot_sim')\n"
            "pkg = types.ModuleType('mirosot_sim')\n"
            "pkg.__path__ = list(spec.submodule_search_locations)\n"
            "sys.modules['mirosot_sim'] = pkg\n"
        )
        + code
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    loaded = set(out.stdout.split())
    for name in forbidden:
        assert not any(m == name or m.startswith(name + ".") for m in loaded), (module, name)
