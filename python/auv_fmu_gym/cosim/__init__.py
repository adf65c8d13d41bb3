"""Co-simulation: the closed loops as SSP and OSP systems, for FMPy, libcosim and Ecos."""
