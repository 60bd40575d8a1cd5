"""Replication of vision-based swarm navigation via reinforcement and imitation learning.

The world (Sec. II) lives in :mod:`replicate.world`, the RL interfaces in :mod:`replicate.envs`.
"""

from replicate.envs.parallel import parallel_env
from replicate.envs.vec_env import SwarmVecEnv
from replicate.world.camera import depth_features, minpool_depth, render_depth
from replicate.world.config import CameraConfig, WorldConfig
from replicate.world.forest import Forests, Stream, generate_forests
from replicate.world.swarm import Outcome, SwarmWorld

__all__ = [
    "CameraConfig", "Forests", "Outcome", "Stream", "SwarmVecEnv", "SwarmWorld", "WorldConfig",
    "depth_features", "generate_forests", "minpool_depth", "parallel_env", "render_depth",
]
