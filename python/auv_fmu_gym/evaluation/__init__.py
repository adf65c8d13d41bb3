"""Evaluation: flying controllers on the suites' scenarios (`evaluate`), the PID gains files and the Optuna search
for them (`pid_search`), statistics across training seeds (`seeds`) and figures (`plot`)."""
