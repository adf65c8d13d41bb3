"""Training: presets (`presets`), the backend-neutral run (`run`: folders, validation, checkpoints, schedules,
provenance), the backends at the edge (`sb3` with `lean_ppo`, `rllib`), the one place that dispatches over them
(`backends`), Ray Tune sweeps (`sweep`) and several runs as processes (`jobs`). Ray is imported only by `rllib` and
`sweep`, Stable-Baselines3 and torch only by the modules that need them."""
