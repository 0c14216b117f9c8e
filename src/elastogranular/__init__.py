"""elastogranular: columns of grains and elastic loops, simulated in LAMMPS."""

__version__ = "0.1.0"
