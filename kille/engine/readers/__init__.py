"""Readers of domain files: YAML (with line numbers), OpenDial XML, imports, validation."""
