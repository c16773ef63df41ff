"""fsiwave.scenes: configuration (TOML ↔ frozen dataclasses) and the scene builders, one module per tank kind.

``build_scene(config)`` imports ``fsiwave.scenes.<config.tank.kind>`` and calls its
``build(config) -> Scene``: adding a tank kind is adding one module with that function (and its name
to ``TankConfig.kind``'s choices).
"""

from __future__ import annotations

import importlib

from fsiwave.scenes.config import Config, ConfigError, dump_toml, load_config

__all__ = ["build_scene", "Config", "ConfigError", "load_config", "dump_toml"]


def build_scene(config: Config):
    """Assemble the :class:`~fsiwave.scenes.base.Scene` of a validated config by dispatching on tank.kind
    (with the floating body of ``[body]`` attached by :func:`fsiwave.scenes.body.attach_body` when
    ``body.mesh`` is set)."""
    kind = config.tank.kind
    try:
        module = importlib.import_module(f"fsiwave.scenes.{kind}")
    except ModuleNotFoundError as exc:
        if exc.name == f"fsiwave.scenes.{kind}":
            raise ConfigError(f"tank.kind: the {kind!r} tank is not available in this version") from None
        raise
    scene = module.build(config)
    if config.body.mesh:
        from fsiwave.scenes.body import attach_body

        scene = attach_body(scene)
    return scene
