"""Stability studies of foilers (thesis Part III): static indices, dynamic responses, sweeps."""
