import numpy as np
import pytest

from cobra_sim.worlds import World


@pytest.fixture
def flat_world():
    """A perfectly flat 8 m x 8 m world (no slope, so a straight robot stays at rest)."""
    return World(name="flat", description="flat test ground", heights=np.zeros((81, 81)),
                 cell=0.1, origin=(-4.0, -4.0), friction=1.0, seed=0)


@pytest.fixture
def draft_worlds(tmp_path, monkeypatch):
    """A draft worlds.yaml named by COBRA_WORLDS (the terrain design's way to try presets):
    ``use(terrains, adaptation, cave)`` adds presets to ``terrains`` and, if given, replaces the
    phase-2 ``adaptation_terrains`` and updates ``cave`` with the keys of ``cave``."""
    import yaml
    from cobra_sim import worlds

    def use(extra: dict, adaptation: dict | None = None, cave: dict | None = None):
        cfg = worlds.world_config()
        cfg["terrains"].update(extra)
        if adaptation is not None:
            cfg["adaptation_terrains"] = adaptation
        cfg["cave"].update(cave or {})
        path = tmp_path / "draft.yaml"
        path.write_text(yaml.safe_dump(cfg))
        monkeypatch.setenv(worlds.WORLDS_ENV, str(path))
        worlds._config_text.cache_clear()
        worlds._checked_config.cache_clear()
    yield use
    monkeypatch.delenv(worlds.WORLDS_ENV, raising=False)
    worlds._config_text.cache_clear()
    worlds._checked_config.cache_clear()
