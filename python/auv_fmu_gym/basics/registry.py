"""The Gymnasium ids of the environments, the communication step, and the one step cap that the registry and the
environments share."""

from __future__ import annotations

from auv_fmu_gym.basics.agents import AGENTS

NAMESPACE = "auv_fmu"
ENV_IDS = {
    "PathFollowing": f"{NAMESPACE}/PathFollowing-v0",
    "CrossTrack": f"{NAMESPACE}/CrossTrack-v0",
    "VerticalTrack": f"{NAMESPACE}/VerticalTrack-v0",
    "ResidualRudder": f"{NAMESPACE}/ResidualRudder-v0",
    "ResidualElevator": f"{NAMESPACE}/ResidualElevator-v0",
    "PathColav": f"{NAMESPACE}/PathColav-v0",
    "ResidualColav": f"{NAMESPACE}/ResidualColav-v0",
    "PathColavTrack": f"{NAMESPACE}/PathColavTrack-v0",
}
# s: the communication step of every environment, flight and system (the suites' `step`)
STEP = 0.1
MAX_EPISODE_STEPS = 10_000  # the registry's max_episode_steps and the environments' max_steps default
# the collision-avoidance agent's: the authors' 4000 steps (2 x 300 m / 1.5 m/s / 0.1 s, the colav suite's cap)
COLAV_MAX_STEPS = 4000
EPISODE_CAPS = {name: COLAV_MAX_STEPS for name, spec in AGENTS.items() if spec["colav"]}


def register() -> None:
    """Registers every id (once) with its entry point in `auv_fmu_gym.envs`, which gym.make imports on demand, and
    its vector entry point, the native batch (`envs.native`, for gym.make_vec's "vector_entry_point" mode)."""
    import gymnasium as gym

    for name, env_id in ENV_IDS.items():
        if env_id not in gym.registry:
            gym.register(
                id=env_id,
                entry_point=f"auv_fmu_gym.envs:{name}Env",
                vector_entry_point=f"auv_fmu_gym.envs.native:{name}VectorEnv",
                max_episode_steps=EPISODE_CAPS.get(name, MAX_EPISODE_STEPS),
            )
