"""Sensor sources behind one small protocol, and a registry by name."""
