"""tsc_goda: offline traffic-signal control with goal-conditioned diffusion data augmentation (GODA)."""

__version__ = "0.2.0"
