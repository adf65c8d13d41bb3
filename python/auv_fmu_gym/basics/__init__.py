"""What every layer shares and nothing of the package's own: files (the repository root, atomic writes, versioned
TOML), the agents' table (observation prefix, actions, autopilot switches, fin limit, aliases) and the Gymnasium
ids."""
