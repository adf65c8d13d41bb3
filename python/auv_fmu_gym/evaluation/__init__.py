"""Evaluation: controllers (`controllers`) flown on the suites' scenarios (`flight`), their figures (`metrics`), a
suite's evaluation by either backend (`suite_eval`) and its tables (`tables`); the PID gains files and the Optuna
search for them (`pid_search`), statistics across training seeds (`seeds`) and figures (`plot`)."""
