"""One episode of auv_fmu/CrossTrack-v0 on a random path, with a hand-written rudder law in place of an agent.

    .venv/bin/python examples/gym_episode.py [target/fmu/auv_fmu.fmu]

The environment is an ordinary Gymnasium environment: `reset(seed=...)` draws the path (the FMU's own generator),
the start within 5 m of the first waypoint and the current; `step` flies 0.1 s and returns the paper's 16
normalized observations and the Gaussian cross-track reward.
"""

import sys

import gymnasium as gym
import numpy as np

import auv_fmu_gym  # noqa: F401  (registers the auv_fmu/ environments)

fmu = sys.argv[1] if len(sys.argv) > 1 else None
env = gym.make("auv_fmu/CrossTrack-v0", fmu=fmu, n_waypoints=4, current="training")
obs, _ = env.reset(seed=42)
print("path in use:", env.unwrapped.path)
total, steps, e = 0.0, 0, []
while True:
    course_error = obs[10]  # obs_ct[11]: ssa(chi_d - chi) / pi
    rudder = np.clip([-3.0 * course_error], -1.0, 1.0).astype(np.float32)  # positive rudder reduces chi
    obs, reward, terminated, truncated, info = env.step(rudder)
    total += reward
    steps += 1
    e.append(25.0 * obs[12])  # obs_ct[13] = e / 25 m
    if terminated or truncated:
        break
print(
    f"{steps} steps, path complete: {info['is_success']}, episode reward {total:.2f}, "
    f"RMS cross-track error {np.sqrt(np.mean(np.square(e))):.2f} m"
)
env.close()
